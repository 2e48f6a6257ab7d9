// Camera construction, projection and automatic framing.
#include "screwmesh/raytrace/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

namespace {
struct NamedView {
  const char* name;
  View (*view)();
};
constexpr NamedView kViews[] = {{"isometric", View::isometric}, {"front", View::front}, {"top", View::top}, {"side", View::side}};
}  // namespace

const std::vector<std::string>& View::names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const NamedView& v : kViews) out.push_back(v.name);
    return out;
  }();
  return names;
}

View View::named(const std::string& name) {
  std::string list;
  for (const NamedView& v : kViews) {
    if (name == v.name) return v.view();
    list += std::string(list.empty() ? "" : ", ") + v.name;
  }
  throw core::InputError("view", "unknown view '" + name + "' (" + list + ")");
}

View View::from(const Vec3& toward_eye, const Vec3& up) {
  const Vec3 d = toward_eye.normalized();
  // An up parallel to the viewing direction has no image; any perpendicular one will do.
  const Vec3 u = d.cross(up).norm() < 1e-9 * up.norm() ? geom::any_perpendicular(d) : up;
  return {d, u.normalized()};
}

void Camera::set_basis(const Vec3& forward, const Vec3& up, double half_w, double half_h) {
  forward_ = forward.normalized();
  right_ = forward_.cross(up).normalized();
  up_ = right_.cross(forward_);
  half_w_ = half_w;
  half_h_ = half_h;
  for (int i = 0; i < 3; ++i) {
    fwd_[i] = float(forward_[i]);
    rx_[i] = float(right_[i] * half_w);
    ux_[i] = float(up_[i] * half_h);
  }
}

Camera Camera::perspective(const Vec3& eye, const Vec3& target, const Vec3& up, double vfov_deg,
                           double aspect) {
  Camera c;
  c.projection_ = Projection::perspective;
  const double th = std::tan(vfov_deg * M_PI / 360.0);
  c.set_basis(target - eye, View::from(eye - target, up).up, th * aspect, th);
  for (int i = 0; i < 3; ++i) c.eye_[i] = float(eye[i]);
  return c;
}

Camera Camera::perspective_window(const Vec3& eye, const Vec3& forward, const Vec3& up,
                                  double tan_w, double tan_h, double shift_x, double shift_y) {
  Camera c;
  c.projection_ = Projection::perspective;
  c.set_basis(forward, View::from(-forward, up).up, tan_w, tan_h);
  c.shift_x_ = shift_x;
  c.shift_y_ = shift_y;
  const Vec3 centre = c.forward_ + shift_x * c.right_ + shift_y * c.up_;
  for (int i = 0; i < 3; ++i) {
    c.eye_[i] = float(eye[i]);
    c.fwd_[i] = float(centre[i]);
  }
  return c;
}

Camera Camera::orthographic(const Vec3& center, const View& view, double height, double aspect,
                            double back) {
  Camera c;
  c.projection_ = Projection::orthographic;
  c.set_basis(-view.toward_eye, view.up, 0.5 * height * aspect, 0.5 * height);
  const Vec3 eye = center + back * view.toward_eye;
  for (int i = 0; i < 3; ++i) c.eye_[i] = float(eye[i]);
  return c;
}

double Camera::half_height_at(double depth) const {
  return projection_ == Projection::perspective ? depth * half_h_ : half_h_;
}

void Camera::project(const Vec3& p, double& sx, double& sy, double& depth) const {
  const Vec3 local = p - eye();
  depth = local.dot(forward_);
  const double s = projection_ == Projection::perspective ? depth : 1.0;
  sx = (local.dot(right_) / s - shift_x_) / half_w_;
  sy = (local.dot(up_) / s - shift_y_) / half_h_;
}

namespace {

struct Extent {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -Vec3::Constant(std::numeric_limits<double>::infinity());
};

// The points' extent in the view basis (right, up, forward), relative to `origin`.
Extent extent_in(std::span<const Vec3> points, const Vec3& origin, const Vec3& r, const Vec3& u,
                 const Vec3& f) {
  Extent e;
  for (const Vec3& p : points) {
    const Vec3 q = p - origin;
    const Vec3 l(q.dot(r), q.dot(u), q.dot(f));
    e.lo = e.lo.cwiseMin(l);
    e.hi = e.hi.cwiseMax(l);
  }
  return e;
}

}  // namespace

Camera frame_camera(std::span<const Vec3> points, const View& view, Projection projection,
                    int width, int height, double margin, double vfov_deg) {
  const double aspect = double(width) / double(height);
  const Vec3 f = -view.toward_eye;
  const Vec3 r = f.cross(view.up).normalized();
  const Vec3 u = r.cross(f);
  static const Vec3 unit_cube[2] = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  if (points.empty()) points = std::span<const Vec3>(unit_cube, 2);
  const Extent e = extent_in(points, Vec3::Zero(), r, u, f);
  const Vec3 mid = 0.5 * (e.lo + e.hi);
  const Vec3 size = (e.hi - e.lo).cwiseMax(1e-9 * (e.hi - e.lo).norm() + 1e-12);
  const Vec3 center = mid.x() * r + mid.y() * u + mid.z() * f;
  const double fill = 1.0 - 2.0 * margin;

  if (projection == Projection::orthographic) {
    const double h = std::max(size.y(), size.x() / aspect) / fill;
    return Camera::orthographic(center, view, h, aspect, size.z() + size.norm());
  }
  // Pull the eye back along the view until every point is inside the cone of vfov_deg around
  // the extent's centre, then fit the window exactly to the projected extent: an off-axis
  // window centres the picture, which re-aiming the camera would only approximate.
  const double ty = std::tan(vfov_deg * M_PI / 360.0), tx = ty * aspect;
  double distance = 0;
  for (const Vec3& p : points) {
    const Vec3 q = p - center;
    const double x = q.dot(r), y = q.dot(u), z = q.dot(f);
    distance = std::max({distance, std::abs(x) / tx - z, std::abs(y) / ty - z,
                         -z + 1e-3 * size.norm()});
  }
  const Vec3 eye = center - distance * f;
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const Vec3& p : points) {
    const Vec3 q = p - eye;
    const double depth = q.dot(f);
    lo_x = std::min(lo_x, q.dot(r) / depth), hi_x = std::max(hi_x, q.dot(r) / depth);
    lo_y = std::min(lo_y, q.dot(u) / depth), hi_y = std::max(hi_y, q.dot(u) / depth);
  }
  const double half_h = std::max(0.5 * (hi_y - lo_y), 0.5 * (hi_x - lo_x) / aspect) / fill;
  return Camera::perspective_window(eye, f, view.up, half_h * aspect, half_h, 0.5 * (lo_x + hi_x),
                                    0.5 * (lo_y + hi_y));
}

}  // namespace screwmesh::raytrace

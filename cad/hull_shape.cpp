// The exact convex hull of a round rod and points, face by face (hull_shape.h). Every face of the
// hull lies on a plane that supports it (all of the rod and the points on one side) or is swept
// by supporting tangent planes: the rod's cylinder, or the cone from a point to an end circle.
// The planes are found from the few features they can touch (three points; two points and a
// circle; a point and the cylinder; an end circle), the curved faces' angular extents from where
// their tangent planes stop supporting; the faces are then sewn into one shell.
#include "hull_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <Geom_Circle.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cylinder.hxx>

#include "screwmesh/cad/step_writer.h"
#include "screwmesh/core/error.h"

namespace screwmesh::cad {
namespace {

using geom::Vec3;
constexpr double kTwoPi = 2.0 * M_PI;

gp_Pnt pnt(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
gp_Dir dir(const Vec3& d) { return {d.x(), d.y(), d.z()}; }

struct Plane {
  Vec3 n;    // unit, outward
  double d;  // n·x = d on the plane
};

// An angular interval [lo, hi] of an end circle (radians, hi > lo, hi − lo ≤ 2π).
using Arc = std::pair<double, double>;

// The angles where g < 0, as intervals: sampled, each end refined by bisection to rounding.
template <class G>
std::vector<Arc> where_negative(const G& g) {
  constexpr int kSamples = 2048;
  std::vector<bool> in(kSamples);
  int count = 0;
  for (int k = 0; k < kSamples; ++k) count += (in[k] = g(kTwoPi * k / kSamples) < 0);
  if (count == kSamples) return {{0.0, kTwoPi}};
  if (count == 0) return {};
  const auto edge = [&](double x0, double x1) {  // g(x0) and g(x1) on either side of 0
    const bool s0 = g(x0) < 0;
    for (int it = 0; it < 80; ++it) {
      const double m = 0.5 * (x0 + x1);
      ((g(m) < 0) == s0 ? x0 : x1) = m;
    }
    return 0.5 * (x0 + x1);
  };
  int start = 0;
  while (in[start]) ++start;
  std::vector<Arc> out;
  double lo = 0.0;
  for (int k = start + 1; k <= start + kSamples; ++k) {
    const double x0 = kTwoPi * (k - 1) / kSamples, x1 = kTwoPi * k / kSamples;
    const bool a = in[(k - 1) % kSamples], b = in[k % kSamples];
    if (!a && b) lo = edge(x0, x1);
    if (a && !b) {
      const double hi = edge(x0, x1);
      if (hi - lo > 1e-9) out.push_back({lo, hi});
    }
  }
  return out;
}

class HullBuilder {
 public:
  HullBuilder(const geom::ConvexHullSolid& h, const std::string& solid) : solid_(solid) {
    a_ = h.from;
    b_ = h.to;
    r_ = h.radius;
    u_ = (b_ - a_).normalized();
    e1_ = geom::any_perpendicular(u_);
    e2_ = u_.cross(e1_);
    len_ = (b_ - a_).norm();
    double scale = std::max(len_, r_);
    for (const Vec3& p : h.points) scale = std::max(scale, (p - a_).norm());
    eps_ = 1e-9 * scale;
    touch_ = 1e-7 * scale;
    for (const Vec3& p : h.points) {
      const Vec3 q = p - a_;
      double z = q.dot(u_);
      const double rho = (q - z * u_).norm();
      if (rho <= r_ && z >= 0 && z <= len_) continue;  // inside the rod
      // A keel's point meant in an end's plane (its offset square to the axis) lies off it by the
      // rounding of the axes' common normal (7e-8 mm seen): put it there.
      for (const double end : {0.0, len_})
        if (std::abs(z - end) < 1e-6 * scale) z = end;
      const Vec3 x = a_ + z * u_ + (q - q.dot(u_) * u_);
      if (std::none_of(pts_.begin(), pts_.end(), [&](const Vec3& o) { return (o - x).norm() < touch_; })) pts_.push_back(x);
    }
  }

  TopoDS_Shape build() {
    BRepBuilderAPI_Sewing sewing(1e-6 * std::max(1.0, len_));
    for (const Plane& p : supporting_planes()) sewing.Add(plane_face(p));
    for (const Arc& s : where_negative([&](double phi) { return cylinder_excess(phi); }))
      sewing.Add(BRepBuilderAPI_MakeFace(gp_Cylinder(gp_Ax3(pnt(a_), dir(u_), dir(e1_)), r_), s.first, s.second, 0.0, len_).Face());
    for (int end = 0; end < 2; ++end)
      for (std::size_t k = 0; k < pts_.size(); ++k) {
        if (std::abs(u_.dot(pts_[k] - centre(end))) < touch_) continue;  // in the end's plane: no cone
        for (const Arc& s : where_negative([&](double phi) { return cone_excess(end, k, phi); }))
          for (TopExp_Explorer x(cone_face(end, pts_[k], s), TopAbs_FACE); x.More(); x.Next()) sewing.Add(x.Current());
      }
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    if (sewn.ShapeType() != TopAbs_SHELL) fail("the hull's faces do not close one shell");
    TopoDS_Solid s = BRepBuilderAPI_MakeSolid(TopoDS::Shell(sewn)).Solid();
    BRepLib::OrientClosedSolid(s);
    return s;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw core::Error(core::ErrorKind::internal, "solid " + solid_ + ": " + why); }
  Vec3 centre(int end) const { return end == 0 ? a_ : b_; }
  Vec3 radial(double phi) const { return std::cos(phi) * e1_ + std::sin(phi) * e2_; }
  Vec3 tangent(double phi) const { return -std::sin(phi) * e1_ + std::cos(phi) * e2_; }
  Vec3 on(int end, double phi) const { return centre(end) + r_ * radial(phi); }
  // The end circle's farthest reach along n, less d.
  double circle_excess(int end, const Plane& p) const {
    return p.n.dot(centre(end)) + r_ * (p.n - p.n.dot(u_) * u_).norm() - p.d;  // no √(1 − (n·u)²): it rounds to 1e-8
  }
  // How far the features (but point `skip` and end circle `skip_end`) reach beyond the plane.
  double excess(const Plane& p, int skip = -1, int skip_end = -1) const {
    double e = -std::numeric_limits<double>::infinity();
    for (int end = 0; end < 2; ++end)
      if (end != skip_end) e = std::max(e, circle_excess(end, p));
    for (std::size_t k = 0; k < pts_.size(); ++k)
      if (int(k) != skip) e = std::max(e, p.n.dot(pts_[k]) - p.d);
    return e;
  }
  // The cylinder's tangent plane at phi: how far the points reach beyond it.
  double cylinder_excess(double phi) const {
    double e = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : pts_) e = std::max(e, radial(phi).dot(p - a_) - r_);
    return e - eps_;
  }
  // The tangent plane of the cone from point k to end circle `end` along its line through phi:
  // how far the other features reach beyond it.
  double cone_excess(int end, std::size_t k, double phi) const {
    Vec3 n = tangent(phi).cross(on(end, phi) - pts_[k]);
    if (n.dot(radial(phi)) < 0) n = -n;
    if (!(n.norm() > 1e-12)) return 1.0;
    n.normalize();
    return excess({n, n.dot(pts_[k])}, int(k), end) - eps_;
  }

  // Every plane that can bear a face, kept when it supports the hull, once each.
  std::vector<Plane> supporting_planes() const {
    std::vector<Plane> c = {{-u_, -u_.dot(a_)}, {u_, u_.dot(b_)}};  // the end planes
    const std::size_t m = pts_.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3 q = pts_[i] - a_, across = q - q.dot(u_) * u_;
      const double rho = across.norm();
      if (rho > r_) {  // the planes through the point along the rod, tangent to its cylinder
        const double theta = std::atan2(across.dot(e2_), across.dot(e1_)), w = std::acos(r_ / rho);
        for (const double phi : {theta - w, theta + w}) c.push_back({radial(phi), radial(phi).dot(a_) + r_});
      }
      for (std::size_t j = i + 1; j < m; ++j) {
        for (int end = 0; end < 2; ++end) add_two_points_and_circle(c, pts_[i], pts_[j], end);
        for (std::size_t k = j + 1; k < m; ++k) {
          const Vec3 n = (pts_[j] - pts_[i]).cross(pts_[k] - pts_[i]);
          if (n.norm() < 1e-12) continue;
          for (const double s : {1.0, -1.0}) c.push_back({s * n.normalized(), s * n.normalized().dot(pts_[i])});
        }
      }
    }
    std::vector<Plane> out;
    for (const Plane& p : c) {
      if (excess(p) > eps_) continue;
      if (std::none_of(out.begin(), out.end(), [&](const Plane& o) { return (o.n - p.n).norm() < 1e-7 && std::abs(o.d - p.d) < touch_; }))
        out.push_back(p);
    }
    return out;
  }

  // The planes through points p and q tangent to end circle `end`: w·((X(φ) − p) × t(φ)) = 0 with
  // w = q − p, i.e. r w·u + β sin φ + γ cos φ = 0.
  void add_two_points_and_circle(std::vector<Plane>& c, const Vec3& p, const Vec3& q, int end) const {
    const Vec3 w = q - p, cp = centre(end) - p;
    const double alpha = r_ * w.dot(u_), beta = -w.dot(cp.cross(e1_)), gamma = w.dot(cp.cross(e2_));
    const double R = std::hypot(beta, gamma);
    if (!(R > 1e-12) || std::abs(alpha) > R) return;
    const double delta = std::atan2(beta, gamma), spread = std::acos(std::clamp(-alpha / R, -1.0, 1.0));
    for (const double phi : {delta + spread, delta - spread}) {
      Vec3 n = w.cross(on(end, phi) - p);
      if (n.norm() < 1e-12 || std::abs(n.normalized().dot(u_)) > 1 - 1e-12) continue;
      n.normalize();
      if (n.dot(radial(phi)) < 0) n = -n;
      c.push_back({n, n.dot(p)});
    }
  }

  // The face on a supporting plane: an end's disc with the points in its plane (arcs and lines),
  // or the polygon of the points and the circles' points of contact.
  TopoDS_Face plane_face(const Plane& p) const {
    if (std::abs(std::abs(p.n.dot(u_)) - 1) < 1e-12) return end_face(p.n.dot(u_) < 0 ? 0 : 1);
    std::vector<Vec3> v;
    const auto add = [&](const Vec3& x) {  // once: a point of contact may be a point
      if (std::none_of(v.begin(), v.end(), [&](const Vec3& o) { return (o - x).norm() < touch_; })) v.push_back(x);
    };
    for (const Vec3& q : pts_)
      if (std::abs(p.n.dot(q) - p.d) < touch_) add(q);
    for (int end = 0; end < 2; ++end)
      if (std::abs(circle_excess(end, p)) < touch_) add(centre(end) + r_ * (p.n - p.n.dot(u_) * u_).normalized());
    const std::vector<Vec3> loop = convex_loop(v, p.n);
    if (loop.size() < 3) fail("a face of the hull has fewer than three corners");
    BRepBuilderAPI_MakePolygon polygon;
    for (const Vec3& x : loop) polygon.Add(pnt(x));
    polygon.Close();
    return BRepBuilderAPI_MakeFace(polygon.Wire(), true).Face();
  }

  // The points' convex hull in the plane of normal n, counter-clockwise about n (Andrew's chain).
  static std::vector<Vec3> convex_loop(std::vector<Vec3> v, const Vec3& n) {
    const Vec3 x = geom::any_perpendicular(n), y = n.cross(x);
    std::sort(v.begin(), v.end(), [&](const Vec3& a, const Vec3& b) {
      return a.dot(x) != b.dot(x) ? a.dot(x) < b.dot(x) : a.dot(y) < b.dot(y);
    });
    const auto cross = [&](const Vec3& o, const Vec3& a, const Vec3& b) { return (a - o).cross(b - o).dot(n); };
    std::vector<Vec3> h(2 * v.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      while (k >= 2 && cross(h[k - 2], h[k - 1], v[i]) <= 1e-15) --k;
      h[k++] = v[i];
    }
    for (std::size_t i = v.size() - 1, t = k + 1; i-- > 0;) {
      while (k >= t && cross(h[k - 2], h[k - 1], v[i]) <= 1e-15) --k;
      h[k++] = v[i];
    }
    h.resize(k > 1 ? k - 1 : k);
    return h;
  }

  TopoDS_Edge arc_edge(int end, double lo, double hi) const {
    const Handle(Geom_Circle) c = new Geom_Circle(gp_Ax2(pnt(centre(end)), dir(u_), dir(e1_)), r_);
    return BRepBuilderAPI_MakeEdge(c, lo, hi).Edge();
  }

  // An end's face: its circle's arcs where no point in its plane stands beyond them, and from
  // arc to arc the outer chain of the points in the gap.
  TopoDS_Face end_face(int end) const {
    const Vec3 c = centre(end);
    std::vector<Vec3> in_plane;
    for (const Vec3& q : pts_)
      if (std::abs(u_.dot(q - c)) < touch_) in_plane.push_back(q);
    const std::vector<Arc> arcs = where_negative([&](double phi) {
      double e = -std::numeric_limits<double>::infinity();
      for (const Vec3& q : in_plane) e = std::max(e, radial(phi).dot(q - c) - r_);
      return e - eps_;
    });
    if (arcs.empty()) fail("an end of the hull lies inside its points");
    BRepBuilderAPI_MakeWire wire;
    const auto angle = [&](const Vec3& q) { return std::atan2((q - c).dot(e2_), (q - c).dot(e1_)); };
    for (std::size_t i = 0; i < arcs.size(); ++i) {
      wire.Add(arc_edge(end, arcs[i].first, arcs[i].second));
      if (arcs.size() == 1 && arcs[0].second - arcs[0].first >= kTwoPi - 1e-12) break;
      const double from = arcs[i].second, to = arcs[(i + 1) % arcs.size()].first + (i + 1 == arcs.size() ? kTwoPi : 0.0);
      // The gap's points by angle, then Graham's scan about the centre: the outer chain.
      std::vector<std::pair<double, Vec3>> gap;
      for (const Vec3& q : in_plane) {
        double t = angle(q);
        while (t < from) t += kTwoPi;
        if (t < to && (q - c).norm() > r_) gap.push_back({t, q});
      }
      std::sort(gap.begin(), gap.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      std::vector<Vec3> chain{on(end, from)};
      const auto turn = [&](const Vec3& o, const Vec3& p, const Vec3& q) { return (p - o).cross(q - o).dot(u_); };
      std::vector<Vec3> seq;
      for (const auto& g : gap) seq.push_back(g.second);
      seq.push_back(on(end, to));
      for (const Vec3& q : seq) {
        while (chain.size() >= 2 && turn(chain[chain.size() - 2], chain.back(), q) <= 0) chain.pop_back();
        chain.push_back(q);
      }
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) wire.Add(BRepBuilderAPI_MakeEdge(pnt(chain[k]), pnt(chain[k + 1])).Edge());
    }
    if (!wire.IsDone()) fail("an end face of the hull is no closed loop");
    return BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
  }

  // The cone from p to the arc: the ruled surface of the lines from p to the arc's points.
  TopoDS_Shape cone_face(int end, const Vec3& p, const Arc& s) const {
    BRepOffsetAPI_ThruSections ruled(false, true);
    ruled.AddWire(BRepBuilderAPI_MakeWire(arc_edge(end, s.first, s.second)).Wire());
    ruled.AddVertex(BRepBuilderAPI_MakeVertex(pnt(p)).Vertex());
    ruled.Build();
    if (!ruled.IsDone()) fail("a cone of the hull could not be made");
    return ruled.Shape();
  }

  std::string solid_;
  Vec3 a_, b_, u_, e1_, e2_;
  double r_ = 0, len_ = 0, eps_ = 0, touch_ = 0;
  std::vector<Vec3> pts_;
};

// A ball and a point outside it: the sphere and the cone tangent to it, turned from a profile.
TopoDS_Shape ball_hull(const geom::ConvexHullSolid& h, const std::string& solid) {
  std::vector<Vec3> out;
  for (const Vec3& p : h.points)
    if ((p - h.from).norm() > h.radius && std::none_of(out.begin(), out.end(), [&](const Vec3& o) { return (o - p).norm() < 1e-9; }))
      out.push_back(p);
  if (out.empty()) return BRepPrimAPI_MakeSphere(pnt(h.from), h.radius).Shape();
  if (out.size() > 1) throw core::Error(core::ErrorKind::internal, "solid " + solid + ": a ball's hull with more than one point is not built");
  const Vec3 c = h.from, w = (out[0] - c).normalized(), e = geom::any_perpendicular(w);
  const double dist = (out[0] - c).norm(), alpha = std::acos(h.radius / dist);
  const auto at = [&](double t) { return c + h.radius * (std::cos(t) * w + std::sin(t) * e); };
  const Vec3 touch = at(alpha), pole = at(M_PI);
  BRepBuilderAPI_MakeWire wire;
  wire.Add(BRepBuilderAPI_MakeEdge(pnt(out[0]), pnt(touch)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(pnt(touch), pnt(at(0.5 * (alpha + M_PI))), pnt(pole)).Value()).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(pnt(pole), pnt(out[0])).Edge());
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
  return BRepPrimAPI_MakeRevol(face, gp_Ax1(pnt(c), dir(w)), kTwoPi).Shape();
}

}  // namespace

TopoDS_Shape hull_shape(const geom::ConvexHullSolid& hull, const std::string& solid) {
  if (!(hull.radius > 0)) throw core::Error(core::ErrorKind::internal, "solid " + solid + ": a hull's rod has no radius");
  if ((hull.to - hull.from).norm() < 1e-12) return ball_hull(hull, solid);
  return HullBuilder(hull, solid).build();
}

}  // namespace screwmesh::cad

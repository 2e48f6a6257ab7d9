#pragma once
// Camera: a perspective or orthographic look-at camera, the named views of a technical drawing
// (world z up) and automatic framing of a set of points.
#include <span>
#include <string>
#include <vector>

#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

using geom::Vec3;

enum class Projection { perspective, orthographic };

// A viewing direction: `toward_eye` points from the scene to the eye (unit), `up` is the world
// direction that is drawn upward (not parallel to toward_eye).
struct View {
  Vec3 toward_eye = Vec3(1, -1, 1).normalized();
  Vec3 up = Vec3::UnitZ();

  // isometric: from (+x, −y, +z); front: from −y; side: from +x; top: from +z with +y up.
  static View isometric() { return {Vec3(1, -1, 1).normalized(), Vec3::UnitZ()}; }
  static View front() { return {-Vec3::UnitY(), Vec3::UnitZ()}; }
  static View side() { return {Vec3::UnitX(), Vec3::UnitZ()}; }
  static View top() { return {Vec3::UnitZ(), Vec3::UnitY()}; }
  // The named views, in the order docs/spec.md lists them: isometric, front, top, side.
  static const std::vector<std::string>& names();
  // The view of one of names(); InputError("view") for any other name.
  static View named(const std::string& name);
  // Looking from direction `toward_eye` (any non-zero length) with `up` drawn upward.
  static View from(const Vec3& toward_eye, const Vec3& up = Vec3::UnitZ());
};

// The eye ray through a film position: origin and unit direction, in world units.
struct CameraRay {
  float ox, oy, oz;
  float dx, dy, dz;
};

class Camera {
 public:
  // Eye at `eye` looking at `target`; vertical field of view in degrees; aspect = width / height.
  static Camera perspective(const Vec3& eye, const Vec3& target, const Vec3& up, double vfov_deg,
                            double aspect);
  // The general perspective camera: looking along `forward` through the window whose half width
  // and half height are tan_w, tan_h (at unit distance) and whose centre is shifted by
  // (shift_x, shift_y) along right and up (an off-axis, view-camera frustum).
  static Camera perspective_window(const Vec3& eye, const Vec3& forward, const Vec3& up,
                                   double tan_w, double tan_h, double shift_x, double shift_y);
  // Parallel rays along −view.toward_eye through a window of `height` world units centred on
  // `center`; the ray origins lie `back` world units in front of center, toward the eye.
  static Camera orthographic(const Vec3& center, const View& view, double height, double aspect,
                             double back);

  // The ray through film position (sx, sy) ∈ [−1, 1]² (x to the right, y upward).
  CameraRay ray(float sx, float sy) const {
    if (projection_ == Projection::perspective) {
      float dx = fwd_[0] + sx * rx_[0] + sy * ux_[0];
      float dy = fwd_[1] + sx * rx_[1] + sy * ux_[1];
      float dz = fwd_[2] + sx * rx_[2] + sy * ux_[2];
      const float inv = 1.0f / __builtin_sqrtf(dx * dx + dy * dy + dz * dz);
      return {eye_[0], eye_[1], eye_[2], dx * inv, dy * inv, dz * inv};
    }
    return {eye_[0] + sx * rx_[0] + sy * ux_[0], eye_[1] + sx * rx_[1] + sy * ux_[1],
            eye_[2] + sx * rx_[2] + sy * ux_[2], fwd_[0], fwd_[1], fwd_[2]};
  }

  Projection projection() const { return projection_; }
  Vec3 eye() const { return Vec3(eye_[0], eye_[1], eye_[2]); }
  Vec3 forward() const { return forward_; }  // unit, from the eye into the scene
  Vec3 right() const { return right_; }      // unit
  Vec3 up() const { return up_; }            // unit
  // World size of one unit of film coordinate at distance `depth` along forward (the half-height
  // of the view there); constant for orthographic cameras.
  double half_height_at(double depth) const;
  // Film coordinates (sx, sy) of world point p, and its depth along forward.
  void project(const Vec3& p, double& sx, double& sy, double& depth) const;

 private:
  void set_basis(const Vec3& forward, const Vec3& up, double half_w, double half_h);

  Projection projection_ = Projection::perspective;
  Vec3 forward_ = -Vec3::UnitZ(), right_ = Vec3::UnitX(), up_ = Vec3::UnitY();
  double half_w_ = 1, half_h_ = 1;  // tan of the half angles, or half window size (orthographic)
  double shift_x_ = 0, shift_y_ = 0;  // perspective window centre, tan at unit distance
  float eye_[3] = {0, 0, 0};
  float fwd_[3] = {0, 0, -1}, rx_[3] = {1, 0, 0}, ux_[3] = {0, 1, 0};  // scaled for ray()
};

// A camera that sees every point from `view`, the points' extent filling the image up to
// `margin` (fraction of the image size on each side). width, height in pixels.
// Perspective: the eye distance that fits the points in a vertical field of view of vfov_deg,
// then an off-axis window fitted exactly to them (so the field of view ends up at most vfov_deg).
Camera frame_camera(std::span<const Vec3> points, const View& view, Projection projection,
                    int width, int height, double margin = 0.05, double vfov_deg = 30.0);

}  // namespace screwmesh::raytrace

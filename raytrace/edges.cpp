// Silhouette and crease lines from the corner rays of each tile.
#include "edges.h"

#include <cmath>
#include <limits>
#include <vector>
#include "screwmesh/core/angle_units.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

namespace {

constexpr std::uint32_t kNothing = 0xffffffffu;
constexpr std::uint32_t kFirstTube = 0x40000000u;
// A neighbour further than this many pixel sizes off a corner's tangent plane lies on another
// sheet of surface: the pair straddles a silhouette.
constexpr float kSilhouettePixels = 2.0f;

}  // namespace

EdgeDetector::EdgeDetector(const Scene::Impl& scene, const Camera& camera,
                           const RenderOptions& options)
    : scene_(scene),
      camera_(camera),
      width_(options.width),
      height_(options.height),
      silhouettes_(options.silhouettes),
      creases_(options.creases),
      cos_crease_(float(std::cos(options.crease_angle_deg * core::kRadiansPerDegree))) {
  const double h0 = camera.half_height_at(0.0), h1 = camera.half_height_at(1.0);
  pixel_constant_ = float(2.0 * h0 / height_);
  pixel_per_depth_ = float(2.0 * (h1 - h0) / height_);
}

float EdgeDetector::discontinuity(const Corner& a, const Corner& b) const {
  if (a.id != b.id) return silhouettes_ ? 1.0f : 0.0f;
  if (a.id == kNothing) return 0.0f;
  if (silhouettes_) {
    const float pixel = pixel_constant_ + pixel_per_depth_ * std::max(a.depth, b.depth);
    const Vec3f ab = b.p - a.p;
    const float off = std::max(std::abs(dot(a.ng, ab)), std::abs(dot(b.ng, ab)));
    if (off > kSilhouettePixels * pixel) return 1.0f;
  }
  // Tubes are round: their normals turn fast across a few pixels, which is not a crease.
  if (creases_ && a.id < kFirstTube && dot(a.ns, b.ns) < cos_crease_) return 1.0f;
  return 0.0f;
}

template <int W>
EdgeDetector::Corner EdgeDetector::corner(const RTCRayHitNt<W>& rh, int i) const {
  Corner k;
  if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
    k.id = kNothing;
    return k;
  }
  const Vec3f d{rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]};
  const unsigned prim = rh.hit.primID[i];
  const SceneObject& o = scene_.objects[rh.hit.geomID[i]];
  const TriangleHit hit = measure_hit(o, prim, {rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]}, d,
                                      rh.ray.tfar[i]);
  k.id = scene_.object_id(rh.hit.geomID[i], prim);
  k.p = hit.p;
  k.ng = hit.ng;
  if (dot(k.ng, d) > 0) k.ng = -k.ng;
  k.ns = k.ng;
  if (o.is_tubes) {
    k.p = on_tube(o, o.triangle_segment[prim], k.p, 0.0f, k.ng);
    k.ns = k.ng;
  } else {
    k.ns = normalize(corner_normal(o, prim, hit.u, hit.v));
    if (dot(k.ns, k.ng) < 0) k.ns = -k.ns;
  }
  k.depth = float((Vec3(k.p.x, k.p.y, k.p.z) - camera_.eye()).dot(camera_.forward()));
  return k;
}

template <int W>
void EdgeDetector::tile(Tracer<W>& tracer, int x0, int y0, int x1, int y1, float* coverage) const {
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1, n = cw * ch;
  std::vector<Corner> corners(static_cast<std::size_t>(n));
  // Packet k + 1 is traced before packet k's corners are measured (trace_ahead).
  trace_ahead<W>(
      tracer, scene_, (n + W - 1) / W,
      [&](int k, IntersectPacket<W>& p) {
        for (int i = 0; i < W; ++i) {
          const int c = k * W + i;
          const int cx = x0 + (c < n ? c % cw : 0), cy = y0 + (c < n ? c / cw : 0);
          const CameraRay r = camera_.ray(2.0f * float(cx) / float(width_) - 1.0f,
                                          1.0f - 2.0f * float(cy) / float(height_));
          set_lane<W>(p, i, c < n, r.ox, r.oy, r.oz, r.dx, r.dy, r.dz);
        }
      },
      [&](int k, const IntersectPacket<W>& p) {
        for (int i = 0; i < W && k * W + i < n; ++i) corners[std::size_t(k * W + i)] = corner<W>(p.rayhit, i);
      });
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Corner& c00 = corners[std::size_t((y - y0) * cw + (x - x0))];
      const Corner& c10 = corners[std::size_t((y - y0) * cw + (x - x0) + 1)];
      const Corner& c01 = corners[std::size_t((y - y0 + 1) * cw + (x - x0))];
      const Corner& c11 = corners[std::size_t((y - y0 + 1) * cw + (x - x0) + 1)];
      coverage[(y - y0) * (x1 - x0) + (x - x0)] =
          0.5f * (discontinuity(c00, c11) + discontinuity(c10, c01));
    }
}

template void EdgeDetector::tile<4>(Tracer<4>&, int, int, int, int, float*) const;
template void EdgeDetector::tile<8>(Tracer<8>&, int, int, int, int, float*) const;
template void EdgeDetector::tile<16>(Tracer<16>&, int, int, int, int, float*) const;

}  // namespace screwmesh::raytrace

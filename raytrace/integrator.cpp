// The technical-figure integrator: direct light from one soft key light, ambient occlusion.
#include "integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

namespace {

inline Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3f operator-(Vec3f a) { return {-a.x, -a.y, -a.z}; }
inline Vec3f operator*(float s, Vec3f a) { return {s * a.x, s * a.y, s * a.z}; }
inline float dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3f normalize(Vec3f a) { return (1.0f / std::sqrt(dot(a, a))) * a; }
inline Vec3f to_f(const Vec3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

// A unit vector perpendicular to unit n, and a third completing the frame (Duff et al. 2017).
inline void orthonormal_basis(Vec3f n, Vec3f& t1, Vec3f& t2) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
  t1 = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
  t2 = {b, sign + n.y * n.y * a, -n.y};
}

constexpr float kInf = std::numeric_limits<float>::infinity();

// Shading weights of the look: ambient (sky, occluded) and key (direct, shadowed).
constexpr float kAmbient = 0.42f, kKey = 0.72f, kSpecular = 0.10f;
// Occlusion darkens the sky light to this fraction at most: deep folds stay readable, and the
// few occlusion rays a pixel affords show less grain.
constexpr float kOcclusionFloor = 0.3f;

// x⁴⁸, the Blinn-Phong lobe of the look, by squaring (powf is a tenth of the shading time).
inline float shininess_lobe(float x) {
  const float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  return x16 * x16 * x16;
}

// (cos 2πv, sin 2πv) for v in [0, 1), to 4e-7: the sampled directions need no more, and this
// is the same arithmetic on every CPU (libm's sincosf takes another path on FMA machines) at a
// fraction of its cost. Quarter turns are exact; the rest is |x| ≤ π/4 by Taylor to x⁷ / x⁸.
inline void unit_circle(float v, float& c, float& s) {
  // k by truncation (q + ½ ≥ 0), the quarter turn by table: no floor call, no branch to mispredict.
  static constexpr float kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
  const float q = 4.0f * v;
  const int k = int(q + 0.5f);
  const float x = (q - float(k)) * 1.57079633f, x2 = x * x;
  const float sx = x * (1.0f - x2 * (1.0f / 6 - x2 * (1.0f / 120 - x2 * (1.0f / 5040))));
  const float cx = 1.0f - x2 * (0.5f - x2 * (1.0f / 24 - x2 * (1.0f / 720 - x2 * (1.0f / 40320))));
  c = kCos[k & 3] * cx - kSin[k & 3] * sx;
  s = kSin[k & 3] * cx + kCos[k & 3] * sx;
}

template <int W>
void set_ray(RTCRayNt<W>& r, int i, Vec3f o, Vec3f d, float tfar) {
  raytrace::set_ray<W>(r, i, o.x, o.y, o.z, d.x, d.y, d.z, tfar);
}

}  // namespace

Integrator::Integrator(const Scene::Impl& scene, const Camera& camera,
                       const RenderOptions& options)
    : scene_(scene), options_(options) {
  const Vec3& l = options.light_direction;
  light_ = normalize(to_f(l.x() * camera.right() + l.y() * camera.up() - l.z() * camera.forward()));
  orthonormal_basis(light_, light_t1_, light_t2_);
  light_tan_ = float(std::tan(options.light_radius_deg * M_PI / 180.0));
  const double diagonal = std::max(scene.bounds.diagonal(), 1e-30);
  ao_distance_ = float(options.ao_radius * diagonal);
  epsilon_ = float(2e-5 * diagonal);
  const bool white = options.background == Background::white;
  for (int k = 0; k < 4; ++k) background_[k] = white ? 1.0f : 0.0f;
}

template <int W>
Vec3f Integrator::surface_at(const RTCRayHitNt<W>& rh, int i, Vec3f dir, SurfaceLanes<W>& s) const {
  const SceneObject& o = scene_.objects[rh.hit.geomID[i]];
  const unsigned prim = rh.hit.primID[i];
  const TriangleHit hit = measure_hit(o, prim, {rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]},
                                      dir, rh.ray.tfar[i]);
  Vec3f ng = hit.ng;
  if (dot(ng, dir) > 0) ng = -ng;  // two-sided: open surfaces are seen from both sides
  s.opacity[i] = o.opacity;
  s.beyond[i] = hit.p + epsilon_ * dir;
  if (o.is_tubes) {
    const std::uint32_t segment = o.triangle_segment[prim];
    const float* c = &o.line_colors[3 * o.segment_line[segment]];
    s.albedo[i] = {c[0], c[1], c[2]};
    s.position[i] = on_tube(o, segment, hit.p, epsilon_, s.normal[i]);
    return s.normal[i];  // the exact tube's: its facets must not cut the light off
  }
  s.albedo[i] = {o.color[0], o.color[1], o.color[2]};
  Vec3f n = normalize(corner_normal(o, prim, hit.u, hit.v));
  if (dot(n, ng) < 0) n = -n;
  s.normal[i] = n;
  s.position[i] = hit.p + epsilon_ * ng;
  return ng;
}

template <int W>
void Integrator::key_light(Sample2 ls, Vec3f dir, Vec3f ng, int i, SurfaceLanes<W>& s,
                           OccludedPacket<W>& shadow) const {
  // A direction in the key light's cone (uniform on the disc of its tangent plane).
  const float r = light_tan_ * std::sqrt(ls.u);
  float cphi, sphi;
  unit_circle(ls.v, cphi, sphi);
  const Vec3f l = normalize(light_ + (r * cphi) * light_t1_ + (r * sphi) * light_t2_);
  const Vec3f n = s.normal[i];
  const float ndotl = dot(n, l);
  s.key[i] = ndotl > 0 && dot(ng, l) > 0 ? ndotl : 0.0f;
  const Vec3f h = normalize(l + -dir);  // Blinn-Phong half vector
  s.specular[i] = s.key[i] > 0 ? shininess_lobe(std::max(dot(n, h), 0.0f)) : 0.0f;
  if (s.key[i] > 0 && options_.shadows) {
    shadow.valid[i] = -1;
    set_ray<W>(shadow.ray, i, s.position[i], l, kInf);
  }
}

template <int W>
void Integrator::surface(const IntersectPacket<W>& camera, const PixelSampler* samplers,
                         std::uint32_t index, SurfaceLanes<W>& s, OccludedPacket<W>& shadow) const {
  const RTCRayHitNt<W>& rh = camera.rayhit;
  for (int i = 0; i < W; ++i) {
    s.hit[i] = camera.valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    s.opacity[i] = 1.0f;
    if (!s.hit[i]) continue;
    const Vec3f dir{rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]};
    s.light_normal[i] = surface_at<W>(rh, i, dir, s);
    key_light<W>(samplers[i].get(index * std::uint32_t(options_.shadow_samples), 1), dir, s.light_normal[i], i, s, shadow);
  }
}

template <int W>
void Integrator::ambient(Tracer<W>& tracer, const SurfaceLanes<W>& s, const PixelSampler* samplers,
                         std::uint32_t index, float* unoccluded) const {
  const int n_ao = options_.ao_samples;
  for (int i = 0; i < W; ++i) unoccluded[i] = n_ao > 0 ? 0.0f : 1.0f;
  if (n_ao == 0) return;
  Vec3f t1[W], t2[W];  // a frame about each shading normal, for all its occlusion rays
  for (int i = 0; i < W; ++i)
    if (s.hit[i]) orthonormal_basis(s.normal[i], t1[i], t2[i]);
  for (int k = 0; k < n_ao; ++k) {
    OccludedPacket<W> ao;
    for (int i = 0; i < W; ++i) {
      if (!s.hit[i]) {
        ao.valid[i] = 0;
        set_inactive<W>(ao.ray, i);
        continue;
      }
      // Cosine-weighted direction about the shading normal (Malley's method).
      const Sample2 u = samplers[i].get(index * std::uint32_t(n_ao) + std::uint32_t(k), 2);
      const float r = std::sqrt(u.u);
      float cphi, sphi;
      unit_circle(u.v, cphi, sphi);
      const Vec3f d = (r * cphi) * t1[i] + (r * sphi) * t2[i] + std::sqrt(std::max(0.0f, 1.0f - u.u)) * s.normal[i];
      ao.valid[i] = -1;
      set_ray<W>(ao.ray, i, s.position[i], d, ao_distance_);
    }
    tracer.occluded(ao, tracer.counts.occlusion);
    for (int i = 0; i < W; ++i)
      if (s.hit[i] && ao.ray.tfar[i] >= 0) unoccluded[i] += 1.0f / float(n_ao);
  }
}

template <int W>
void Integrator::shade(Tracer<W>& tracer, const IntersectPacket<W>& camera,
                       const PixelSampler* samplers, std::uint32_t index, float (*rgba)[4]) const {
  // What a lane still sees through the layers so far; lanes stop at an opaque hit or a miss.
  float through[W];
  for (int i = 0; i < W; ++i) {
    through[i] = 1.0f;
    for (int c = 0; c < 4; ++c) rgba[i][c] = 0.0f;
  }
  IntersectPacket<W> next;
  const IntersectPacket<W>* layer = &camera;
  for (int depth = 0;; ++depth) {
    SurfaceLanes<W> s;
    float color[W][4];
    shade_layer<W>(tracer, *layer, samplers, index, s, color);
    bool more = false;
    bool goes_on[W];
    for (int i = 0; i < W; ++i) {
      goes_on[i] = false;
      if (!layer->valid[i]) continue;
      const float opacity = depth + 1 < kMaxLayers ? s.opacity[i] : 1.0f;
      for (int c = 0; c < 4; ++c) rgba[i][c] += through[i] * opacity * color[i][c];
      through[i] *= 1.0f - opacity;
      goes_on[i] = through[i] > 0.0f;
      more = more || goes_on[i];
    }
    if (!more) return;
    const RTCRayHitNt<W>& rh = layer->rayhit;
    float dir[W][3];
    for (int i = 0; i < W; ++i) dir[i][0] = rh.ray.dir_x[i], dir[i][1] = rh.ray.dir_y[i], dir[i][2] = rh.ray.dir_z[i];
    for (int i = 0; i < W; ++i)
      set_lane<W>(next, i, goes_on[i], s.beyond[i].x, s.beyond[i].y, s.beyond[i].z, dir[i][0], dir[i][1], dir[i][2]);
    tracer.intersect(next, false, tracer.counts.camera);
    layer = &next;
  }
}

template <int W>
void Integrator::shade_layer(Tracer<W>& tracer, const IntersectPacket<W>& camera,
                             const PixelSampler* samplers, std::uint32_t index, SurfaceLanes<W>& s,
                             float (*rgba)[4]) const {
  // The key light through shadow_samples directions of its cone (sampler dimension 1 at
  // index · n + j): the first with the surface, the others on it; lit = unshadowed, averaged.
  const int n = options_.shadow_samples;
  float key_lit[W] = {}, spec_lit[W] = {};
  for (int j = 0; j < n; ++j) {
    OccludedPacket<W> shadow;
    clear(shadow);
    if (j == 0) {
      surface(camera, samplers, index, s, shadow);
    } else {
      const RTCRayHitNt<W>& rh = camera.rayhit;
      for (int i = 0; i < W; ++i)
        if (s.hit[i])
          key_light<W>(samplers[i].get(index * std::uint32_t(n) + std::uint32_t(j), 1),
                       {rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]}, s.light_normal[i], i, s, shadow);
    }
    if (options_.shadows) tracer.occluded(shadow, tracer.counts.shadow);
    for (int i = 0; i < W; ++i) {
      if (!s.hit[i]) continue;
      const float lit = shadow.valid[i] && shadow.ray.tfar[i] < 0 ? 0.0f : 1.0f;
      key_lit[i] += s.key[i] * lit / float(n);
      spec_lit[i] += s.specular[i] * lit / float(n);
    }
  }
  float sky_open[W];
  ambient(tracer, s, samplers, index, sky_open);

  for (int i = 0; i < W; ++i) {
    const float* base = camera.valid[i] ? background_ : nullptr;
    if (!s.hit[i]) {
      for (int c = 0; c < 4; ++c) rgba[i][c] = base ? base[c] : 0.0f;
      continue;
    }
    const float sky = kOcclusionFloor + (1.0f - kOcclusionFloor) * sky_open[i];
    const float diffuse = kAmbient * sky + kKey * key_lit[i];
    const float shine = kSpecular * spec_lit[i];
    rgba[i][0] = s.albedo[i].x * diffuse + shine;
    rgba[i][1] = s.albedo[i].y * diffuse + shine;
    rgba[i][2] = s.albedo[i].z * diffuse + shine;
    rgba[i][3] = 1.0f;
  }
}

#define SCREWMESH_INTEGRATOR_WIDTH(W)                                                         \
  template void Integrator::shade<W>(Tracer<W>&, const IntersectPacket<W>&, const PixelSampler*, \
                                     std::uint32_t, float (*)[4]) const;
SCREWMESH_INTEGRATOR_WIDTH(4)
SCREWMESH_INTEGRATOR_WIDTH(8)
SCREWMESH_INTEGRATOR_WIDTH(16)
#undef SCREWMESH_INTEGRATOR_WIDTH

}  // namespace screwmesh::raytrace

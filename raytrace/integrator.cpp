// The technical-figure integrator: direct light from one soft key light, ambient occlusion.
#include "integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include "screwmesh/core/angle_units.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

namespace {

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

// c²⁴ = x⁴⁸ for c = x², the Blinn-Phong lobe of the look, by squaring (powf is a tenth of the
// shading time).
inline float shininess_lobe(float c) {
  const float c2 = c * c, c4 = c2 * c2, c8 = c4 * c4, c16 = c8 * c8;
  return c16 * c8;
}

// An any-hit packet from the points `from`, every lane off; aim() turns a lane on. The
// origins and the fields that stay are written once for all the packet's rays.
template <int W>
inline void start_rays(OccludedPacket<W>& p, const Vec3Lanes<W>& from) {
  RTCRayNt<W>& r = p.ray;
  for (int i = 0; i < W; ++i) {
    p.valid[i] = 0;
    r.org_x[i] = from.x[i], r.org_y[i] = from.y[i], r.org_z[i] = from.z[i];
    r.dir_x[i] = 0.0f, r.dir_y[i] = 0.0f, r.dir_z[i] = 1.0f;
    r.tnear[i] = 0.0f, r.tfar[i] = -kInf, r.time[i] = 0.0f;
    r.mask[i] = 0u, r.id[i] = unsigned(i), r.flags[i] = 0;
  }
}

// Lane i of a packet from start_rays: along d over [0, tfar] where `on`, else off (tfar = −∞,
// which keeps it out where Embree splits a packet by tnear ≤ tfar, tracer.h's set_lane).
template <int W>
inline void aim(OccludedPacket<W>& p, int i, bool on, Vec3f d, float tfar) {
  RTCRayNt<W>& r = p.ray;
  const std::uint32_t m = 0u - std::uint32_t(on);
  p.valid[i] = -int(on);
  r.dir_x[i] = select(m, d.x, 0.0f), r.dir_y[i] = select(m, d.y, 0.0f), r.dir_z[i] = select(m, d.z, 1.0f);
  r.tfar[i] = select(m, tfar, -kInf);
  r.mask[i] = m;
}

}  // namespace

Integrator::Integrator(const Scene::Impl& scene, const Camera& camera,
                       const RenderOptions& options)
    : scene_(scene), options_(options) {
  const Vec3& l = options.light_direction;
  light_ = normalize(to_f(l.x() * camera.right() + l.y() * camera.up() - l.z() * camera.forward()));
  orthonormal_basis(light_, light_t1_, light_t2_);
  light_cap_ = float(1.0 - std::cos(options.light_radius_deg * core::kRadiansPerDegree));
  const double diagonal = std::max(scene.bounds.diagonal(), 1e-30);
  ao_distance_ = float(options.ao_radius * diagonal);
  epsilon_ = float(2e-5 * diagonal);
  const bool white = options.background == Background::white;
  for (int k = 0; k < 4; ++k) background_[k] = white ? 1.0f : 0.0f;
  avx2_ = scene.device.isa() == "avx2";
  // Every light and occlusion sample index a render reaches: index · n + j, j < n.
  const std::size_t indices = std::size_t(options.samples_per_pixel) *
                              std::size_t(std::max(options.shadow_samples, options.ao_samples));
  if (indices <= kMaxTurns)
    for (std::size_t k = 0; k < indices; ++k) turns_.push_back(SampleTurn::at(std::uint32_t(k)));
}


template <int W>
void Integrator::surface_at(const RTCRayHitNt<W>& rh, int i, Vec3f dir, SurfaceLanes<W>& s) const {
  const SceneObject& o = scene_.objects[rh.hit.geomID[i]];
  const unsigned prim = rh.hit.primID[i];
  const TriangleHit hit = measure_hit(o, prim, {rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]},
                                      dir, rh.ray.tfar[i]);
  Vec3f ng = hit.ng;
  if (dot(ng, dir) > 0) ng = -ng;  // two-sided: open surfaces are seen from both sides
  s.opacity[i] = o.opacity;
  s.beyond.set(i, hit.p + epsilon_ * dir);
  if (o.is_tubes) {
    const std::uint32_t segment = o.triangle_segment[prim];
    const float* c = &o.line_colors[3 * o.segment_line[segment]];
    s.albedo.set(i, {c[0], c[1], c[2]});
    Vec3f n;
    s.position.set(i, on_tube(o, segment, hit.p, epsilon_, n));
    s.normal.set(i, n);
    s.light_normal.set(i, n);  // the exact tube's: its facets must not cut the light off
    return;
  }
  s.albedo.set(i, {o.color[0], o.color[1], o.color[2]});
  Vec3f n = normalize(corner_normal(o, prim, hit.u, hit.v));
  if (dot(n, ng) < 0) n = -n;
  s.normal.set(i, n);
  s.position.set(i, hit.p + epsilon_ * ng);
  s.light_normal.set(i, ng);
}

template <int W>
void Integrator::surface(const IntersectPacket<W>& camera, SurfaceLanes<W>& s) const {
  const RTCRayHitNt<W>& rh = camera.rayhit;
  for (int i = 0; i < W; ++i) {
    s.hit[i] = camera.valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    s.opacity[i] = 1.0f;
    if (s.hit[i]) {
      surface_at<W>(rh, i, {rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]}, s);
      continue;
    }
    for (Vec3Lanes<W>* v : {&s.position, &s.normal, &s.albedo, &s.light_normal, &s.beyond})
      v->set(i, {0.0f, 0.0f, 0.0f});
  }
}

template <int W>
void Integrator::key_light(const SampleLanes<W>& samples, std::uint32_t index, SurfaceLanes<W>& s,
                           OccludedPacket<W>& shadow) const {
  const SampleTurn turn = turn_at(index);
  // Copies: the stores below could alias *this as far as the compiler knows.
  const bool shadows = options_.shadows;
  const float cap = light_cap_;
  const Vec3f axis = light_, t1 = light_t1_, t2 = light_t2_;
#pragma GCC ivdep
  for (int i = 0; i < W; ++i) {
    // A direction in the key light's cone, uniform in solid angle: 1 − cos θ = u (1 − cos θmax),
    // and sin²θ as (1 − cos θ)(1 + cos θ), which keeps its digits near the cone's axis.
    float u, cphi, sphi;
    samples.get(i, turn, u, cphi, sphi);
    const float one_minus_cos = u * cap;
    const float cos_t = 1.0f - one_minus_cos, sin_t = std::sqrt(one_minus_cos * (2.0f - one_minus_cos));
    const Vec3f l = cos_t * axis + (sin_t * cphi) * t1 + (sin_t * sphi) * t2;
    const float ndotl = dot(s.normal[i], l);
    const bool lit = (s.hit[i] != 0) & (ndotl > 0) & (dot(s.light_normal[i], l) > 0);
    s.key[i] = select(0u - std::uint32_t(lit), ndotl, 0.0f);
    aim<W>(shadow, i, lit & shadows, l, kInf);
  }
}

template <int W>
void Integrator::highlight(const RTCRayHitNt<W>& rh, const SurfaceLanes<W>& s, float* lobe) const {
  const Vec3f axis = light_;
#pragma GCC ivdep
  for (int i = 0; i < W; ++i) {
    // Blinn-Phong: (n · h)⁴⁸ for the half vector h = w / |w| as ((n · w)² / w · w)²⁴, with no
    // square root; zero where n · w < 0.
    const Vec3f n = s.normal[i], w = axis - Vec3f{rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]};
    const float nw = dot(n, w), cos2 = nw * nw / dot(w, w);
    lobe[i] = select(0u - std::uint32_t((s.hit[i] != 0) & (nw > 0)), shininess_lobe(cos2), 0.0f);
  }
}

template <int W>
void Integrator::ambient(Tracer<W>& tracer, const SurfaceLanes<W>& s, const SampleLanes<W>& samples,
                         std::uint32_t index, float* unoccluded) const {
  const int n_ao = options_.ao_samples;
  for (int i = 0; i < W; ++i) unoccluded[i] = n_ao > 0 ? 0.0f : 1.0f;
  if (n_ao == 0) return;
  Vec3Lanes<W> t1, t2;  // a frame about each shading normal, for all its occlusion rays
  for (int i = 0; i < W; ++i) {
    Vec3f a, b;
    orthonormal_basis(s.normal[i], a, b);
    t1.set(i, a), t2.set(i, b);
  }
  const float share = 1.0f / float(n_ao), reach = ao_distance_;
  OccludedPacket<W> ao;
  start_rays<W>(ao, s.position);
  for (int k = 0; k < n_ao; ++k) {
    const SampleTurn turn = turn_at(index * std::uint32_t(n_ao) + std::uint32_t(k));
#pragma GCC ivdep
    for (int i = 0; i < W; ++i) {
      // Cosine-weighted direction about the shading normal (Malley's method).
      float u, c, sn;
      samples.get(i, turn, u, c, sn);
      const float r = std::sqrt(u);
      const Vec3f d = (r * c) * t1[i] + (r * sn) * t2[i] + std::sqrt(std::max(0.0f, 1.0f - u)) * s.normal[i];
      aim<W>(ao, i, s.hit[i] != 0, d, reach);
    }
    tracer.occluded(ao, tracer.counts.occlusion);
    for (int i = 0; i < W; ++i) unoccluded[i] += (s.hit[i] != 0) & (ao.ray.tfar[i] >= 0) ? share : 0.0f;
  }
}

template <int W>
void Integrator::shade_packet(Tracer<W>& tracer, const IntersectPacket<W>& camera,
                              const BlockSamplers<W>& samplers, std::uint32_t index,
                              float (*rgba)[4]) const {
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
      set_lane<W>(next, i, goes_on[i], s.beyond.x[i], s.beyond.y[i], s.beyond.z[i], dir[i][0], dir[i][1], dir[i][2]);
    tracer.intersect(next, false, tracer.counts.camera);
    layer = &next;
  }
}

template <int W>
void Integrator::shade_layer(Tracer<W>& tracer, const IntersectPacket<W>& camera,
                             const BlockSamplers<W>& samplers, std::uint32_t index,
                             SurfaceLanes<W>& s, float (*rgba)[4]) const {
  surface<W>(camera, s);
  // The key light through shadow_samples directions of its cone (light sample index · n + j):
  // the cosine toward each where it reaches the surface, averaged; the highlight toward the
  // light's centre, dimmed by the share of those directions that reach it.
  const int n = options_.shadow_samples;
  const float share = 1.0f / float(n);
  float key_lit[W] = {}, reach[W] = {}, lobe[W];
  highlight<W>(camera.rayhit, s, lobe);
  OccludedPacket<W> shadow;
  start_rays<W>(shadow, s.position);
  for (int j = 0; j < n; ++j) {
    key_light<W>(samplers.light, index * std::uint32_t(n) + std::uint32_t(j), s, shadow);
    if (options_.shadows) tracer.occluded(shadow, tracer.counts.shadow);
    for (int i = 0; i < W; ++i) {
      const float lit = (shadow.valid[i] != 0) & (shadow.ray.tfar[i] < 0) ? 0.0f : share;
      key_lit[i] += s.key[i] * lit;
      reach[i] += s.key[i] > 0 ? lit : 0.0f;
    }
  }
  float sky_open[W];
  ambient<W>(tracer, s, samplers.occlusion, index, sky_open);

  for (int i = 0; i < W; ++i) {
    const float sky = kOcclusionFloor + (1.0f - kOcclusionFloor) * sky_open[i];
    const float diffuse = kAmbient * sky + kKey * key_lit[i];
    const float shine = kSpecular * lobe[i] * reach[i];
    // A miss shows the background (nothing in lanes off the image).
    const std::uint32_t hit = 0u - std::uint32_t(s.hit[i] != 0), on = 0u - std::uint32_t(camera.valid[i] != 0);
    rgba[i][0] = select(hit, s.albedo.x[i] * diffuse + shine, select(on, background_[0], 0.0f));
    rgba[i][1] = select(hit, s.albedo.y[i] * diffuse + shine, select(on, background_[1], 0.0f));
    rgba[i][2] = select(hit, s.albedo.z[i] * diffuse + shine, select(on, background_[2], 0.0f));
    rgba[i][3] = select(hit, 1.0f, select(on, background_[3], 0.0f));
  }
}

// One packet width's shading, compiled for the instruction set of the device that traces that
// width: Embree traces 16-wide packets natively only with AVX-512 and 8-wide only with AVX or
// AVX2 (Device::isa() tells which), so the shading runs in vector registers as wide as its
// packets, and no CPU meets an instruction it lacks; a device pinned to a narrower set
// (SCREWMESH_EMBREE_CONFIG) shades in that set too. The helpers are inlined into these. No
// float product becomes an FMA in any of them (none of these sets implies FMA), so every
// width computes the same numbers.
template <>
void Integrator::shade<4>(Tracer<4>& tracer, const IntersectPacket<4>& camera,
                          const BlockSamplers<4>& samplers, std::uint32_t index, float (*rgba)[4]) const {
  shade_packet<4>(tracer, camera, samplers, index, rgba);
}

[[gnu::target("avx")]] void Integrator::shade_avx(Tracer<8>& tracer, const IntersectPacket<8>& camera,
                                                  const BlockSamplers<8>& samplers, std::uint32_t index,
                                                  float (*rgba)[4]) const {
  shade_packet<8>(tracer, camera, samplers, index, rgba);
}

[[gnu::target("avx2")]] void Integrator::shade_avx2(Tracer<8>& tracer, const IntersectPacket<8>& camera,
                                                    const BlockSamplers<8>& samplers, std::uint32_t index,
                                                    float (*rgba)[4]) const {
  shade_packet<8>(tracer, camera, samplers, index, rgba);
}

template <>
void Integrator::shade<8>(Tracer<8>& tracer, const IntersectPacket<8>& camera,
                          const BlockSamplers<8>& samplers, std::uint32_t index, float (*rgba)[4]) const {
  if (avx2_) shade_avx2(tracer, camera, samplers, index, rgba);
  else shade_avx(tracer, camera, samplers, index, rgba);
}

template <>
[[gnu::target("avx512f")]] void Integrator::shade<16>(Tracer<16>& tracer, const IntersectPacket<16>& camera,
                                                      const BlockSamplers<16>& samplers, std::uint32_t index,
                                                      float (*rgba)[4]) const {
  shade_packet<16>(tracer, camera, samplers, index, rgba);
}

}  // namespace screwmesh::raytrace

// The technical-figure integrator: direct light from one soft key light, ambient occlusion.
#include "integrator.h"

#include <cmath>
#include <limits>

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

constexpr float kTwoPi = 6.2831853f;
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

void set_ray(RTCRay16& r, int i, Vec3f o, Vec3f d, float tfar) {
  r.org_x[i] = o.x, r.org_y[i] = o.y, r.org_z[i] = o.z;
  r.dir_x[i] = d.x, r.dir_y[i] = d.y, r.dir_z[i] = d.z;
  r.tnear[i] = 0.0f, r.tfar[i] = tfar, r.time[i] = 0.0f;
  r.mask[i] = 0xffffffffu, r.id[i] = unsigned(i), r.flags[i] = 0;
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

void Integrator::shade(Tracer& tracer, IntersectPacket& camera, const PixelSampler* samplers,
                       std::uint32_t index, float (*rgba)[4]) const {
  const RTCRayHit16& rh = camera.rayhit;
  Vec3f position[kLanes], normal[kLanes], albedo[kLanes];
  float key[kLanes], specular[kLanes];
  OccludedPacket shadow;
  bool hit[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    hit[i] = camera.valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    shadow.valid[i] = 0;
    if (!hit[i]) continue;
    const Vec3f dir{rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]};
    const float t = rh.ray.tfar[i];
    Vec3f ng = normalize({rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]});
    if (dot(ng, dir) > 0) ng = -ng;  // two-sided: open surfaces are seen from both sides
    const SceneObject& o = scene_.objects[rh.hit.geomID[i]];
    const unsigned prim = rh.hit.primID[i];
    Vec3f n = ng;
    if (o.is_tubes) {
      const float* c = &o.line_colors[3 * o.segment_line[prim]];
      albedo[i] = {c[0], c[1], c[2]};
    } else {
      albedo[i] = {o.color[0], o.color[1], o.color[2]};
      const float* cn = &o.corner_normals[9 * prim];
      const float u = rh.hit.u[i], v = rh.hit.v[i], w = 1.0f - u - v;
      const Vec3f s{w * cn[0] + u * cn[3] + v * cn[6], w * cn[1] + u * cn[4] + v * cn[7],
                    w * cn[2] + u * cn[5] + v * cn[8]};
      n = normalize(s);
      if (dot(n, ng) < 0) n = -n;
    }
    position[i] = Vec3f{rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]} + t * dir +
                  epsilon_ * ng;
    normal[i] = n;

    // A direction in the key light's cone (uniform on the disc of its tangent plane).
    const Sample2 ls = samplers[i].get(index, 1);
    const float r = light_tan_ * std::sqrt(ls.u), phi = kTwoPi * ls.v;
    const Vec3f l = normalize(light_ + (r * std::cos(phi)) * light_t1_ +
                              (r * std::sin(phi)) * light_t2_);
    const float ndotl = dot(n, l);
    key[i] = ndotl > 0 && dot(ng, l) > 0 ? ndotl : 0.0f;
    const Vec3f h = normalize(l + -dir);  // Blinn-Phong half vector
    specular[i] = key[i] > 0 ? shininess_lobe(std::max(dot(n, h), 0.0f)) : 0.0f;
    if (key[i] > 0 && options_.shadows) {
      shadow.valid[i] = -1;
      set_ray(shadow.ray, i, position[i], l, kInf);
    }
  }
  if (options_.shadows) tracer.occluded(shadow, tracer.counts.shadow);

  float ambient[kLanes];
  for (int i = 0; i < kLanes; ++i) ambient[i] = 1.0f;
  const int n_ao = options_.ao_samples;
  if (n_ao > 0) {
    for (int i = 0; i < kLanes; ++i) ambient[i] = 0.0f;
    for (int k = 0; k < n_ao; ++k) {
      OccludedPacket ao;
      for (int i = 0; i < kLanes; ++i) {
        ao.valid[i] = hit[i] ? -1 : 0;
        if (!hit[i]) continue;
        // Cosine-weighted direction about the shading normal (Malley's method).
        const Sample2 s = samplers[i].get(index * std::uint32_t(n_ao) + std::uint32_t(k), 2);
        const float r = std::sqrt(s.u), phi = kTwoPi * s.v;
        Vec3f t1, t2;
        orthonormal_basis(normal[i], t1, t2);
        const Vec3f d = (r * std::cos(phi)) * t1 + (r * std::sin(phi)) * t2 +
                        std::sqrt(std::max(0.0f, 1.0f - s.u)) * normal[i];
        set_ray(ao.ray, i, position[i], d, ao_distance_);
      }
      tracer.occluded(ao, tracer.counts.occlusion);
      for (int i = 0; i < kLanes; ++i)
        if (hit[i] && ao.ray.tfar[i] >= 0) ambient[i] += 1.0f / float(n_ao);
    }
  }

  for (int i = 0; i < kLanes; ++i) {
    if (!camera.valid[i]) {
      for (int c = 0; c < 4; ++c) rgba[i][c] = 0.0f;
      continue;
    }
    if (!hit[i]) {
      for (int c = 0; c < 4; ++c) rgba[i][c] = background_[c];
      continue;
    }
    const float lit = options_.shadows && shadow.valid[i] && shadow.ray.tfar[i] < 0 ? 0.0f : 1.0f;
    const float sky = kOcclusionFloor + (1.0f - kOcclusionFloor) * ambient[i];
    const float diffuse = kAmbient * sky + kKey * key[i] * lit;
    const float shine = kSpecular * specular[i] * lit;
    rgba[i][0] = albedo[i].x * diffuse + shine;
    rgba[i][1] = albedo[i].y * diffuse + shine;
    rgba[i][2] = albedo[i].z * diffuse + shine;
    rgba[i][3] = 1.0f;
  }
}

}  // namespace screwmesh::raytrace

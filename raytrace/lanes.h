#pragma once
// Internal: the value types of the shading, one packet lane at a time or all W lanes at once.
// The lane types hold a coordinate an array (structure of arrays, as Embree's packets do), so
// that a loop over the lanes compiles to vector instructions; the shading loops that do so are
// written without branches (a select per lane instead) for that reason.
#include <array>
#include <cmath>
#include <cstdint>

#include "screwmesh/raytrace/sampler.h"

namespace screwmesh::raytrace {

struct Vec3f {
  float x, y, z;
};

inline Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3f operator-(Vec3f a, Vec3f b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3f operator-(Vec3f a) { return {-a.x, -a.y, -a.z}; }
inline Vec3f operator*(float s, Vec3f a) { return {s * a.x, s * a.y, s * a.z}; }
inline float dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3f normalize(Vec3f a) { return (1.0f / std::sqrt(dot(a, a))) * a; }

// A 3-vector in each of W lanes.
template <int W>
struct Vec3Lanes {
  float x[W], y[W], z[W];

  Vec3f operator[](int i) const { return {x[i], y[i], z[i]}; }
  void set(int i, Vec3f v) { x[i] = v.x, y[i] = v.y, z[i] = v.z; }
};

// (cos 2πv, sin 2πv) for v in [0, 1), to 4e-7: the sampled directions need no more, and this
// is the same arithmetic on every CPU (libm's sincosf takes another path on FMA machines) at a
// fraction of its cost. Quarter turns are exact; the rest is |x| ≤ π/4 by Taylor to x⁷ / x⁸.
// No table and no branch (k by truncation, q + ½ ≥ 0; the quarter turn's cosine and sine by
// integer arithmetic), so that a loop over lanes runs it in vector registers.
inline void unit_circle(float v, float& c, float& s) {
  const float q = 4.0f * v;
  const int k = int(q + 0.5f);
  const float x = (q - float(k)) * 1.57079633f, x2 = x * x;
  const float sx = x * (1.0f - x2 * (1.0f / 6 - x2 * (1.0f / 120 - x2 * (1.0f / 5040))));
  const float cx = 1.0f - x2 * (0.5f - x2 * (1.0f / 24 - x2 * (1.0f / 720 - x2 * (1.0f / 40320))));
  // cos and sin of k quarter turns, 1 0 −1 0 and 0 1 0 −1: ±1 masked by k's parity.
  const int sign = 1 - (k & 2), odd = -(k & 1);
  const float ck = float(sign & ~odd), sk = float(sign & odd);
  c = ck * cx - sk * sx;
  s = sk * cx + ck * sx;
}


// What one sample index adds to every lane's and every pixel's rotation: the R2 steps, the
// second (index · 1/φ₂² of a turn) as a turn.
struct SampleTurn {
  std::uint32_t step_a;
  float cos_step, sin_step;

  static SampleTurn at(std::uint32_t index) {
    SampleTurn t;
    t.step_a = index * SampleStream::kStepA;
    unit_circle(SampleStream::unit(index * SampleStream::kStepB), t.cos_step, t.sin_step);
    return t;
  }
};

// One sampler dimension in each of W lanes (a lane a pixel): the streams' rotations.
template <int W>
struct SampleLanes {
  std::uint32_t a[W], b[W];
  float cos_b[W], sin_b[W];  // the second coordinate's rotation as a turn: (cos, sin) of 2π b / 2³²

  SampleLanes() = default;
  // The lanes' streams; with their turns (cos_b, sin_b) where `turns`, for get(i, turn, …).
  SampleLanes(const SampleStream* streams, bool turns) {
    for (int i = 0; i < W; ++i) {
      a[i] = streams[i].a, b[i] = streams[i].b;
      cos_b[i] = 1.0f, sin_b[i] = 0.0f;
      if (turns) unit_circle(SampleStream::unit(b[i]), cos_b[i], sin_b[i]);
    }
  }

  // Point `index` of every lane's stream: (u[i], v[i]).
  void get(std::uint32_t index, float* u, float* v) const {
    for (int i = 0; i < W; ++i) {
      const Sample2 s = SampleStream{a[i], b[i]}.get(index);
      u[i] = s.u, v[i] = s.v;
    }
  }

  // Lane i's point at `turn`: u, and v as the direction (c, s) = (cos 2πv, sin 2πv) — the
  // lane's turn turned on by the step's, six operations where unit_circle takes some thirty.
  // v's rounding to 2⁻²⁴ is left out, so (c, s) is v's turn to within 2π · 2⁻²³. Inline in
  // the caller's loop over lanes, which it leaves vectorisable.
  void get(int i, const SampleTurn& turn, float& u, float& c, float& s) const {
    u = SampleStream::unit(a[i] + turn.step_a);
    c = cos_b[i] * turn.cos_step - sin_b[i] * turn.sin_step;
    s = sin_b[i] * turn.cos_step + cos_b[i] * turn.sin_step;
  }
};

// The samplers of one camera packet's pixels, their three dimensions (Integrator::k…Dimension)
// hashed once for all of the pixel's samples.
template <int W>
struct BlockSamplers {
  SampleLanes<W> film, light, occlusion;

  BlockSamplers(const PixelSampler* pixels, std::uint32_t film_dim, std::uint32_t light_dim,
                std::uint32_t occlusion_dim)
      : film(streams(pixels, film_dim).data(), false),
        light(streams(pixels, light_dim).data(), true),
        occlusion(streams(pixels, occlusion_dim).data(), true) {}

 private:
  static std::array<SampleStream, W> streams(const PixelSampler* pixels, std::uint32_t dim) {
    std::array<SampleStream, W> out;
    for (int i = 0; i < W; ++i) out[std::size_t(i)] = pixels[i].stream(dim);
    return out;
  }
};

}  // namespace screwmesh::raytrace

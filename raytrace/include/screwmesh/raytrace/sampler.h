#pragma once
// PixelSampler: the random numbers of one pixel, a pure function of (seed, pixel, sample index,
// dimension) — so an image depends on the seed only, never on how threads share the tiles.
// Each 2-D dimension is the R2 low-discrepancy sequence (Roberts 2018) over the sample index,
// Cranley-Patterson rotated by a hash of (seed, pixel, dimension): stratified within a pixel,
// uncorrelated between pixels.
#include <cstdint>

namespace screwmesh::raytrace {

// A well-mixed 64-bit hash (splitmix64 finaliser).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct Sample2 {
  float u, v;  // in [0, 1)
};

// One 2-D sequence of one pixel: its rotation hashed once (PixelSampler::stream), then each
// point by two integer multiply-adds, which a packet's lanes compute side by side.
struct SampleStream {
  // R2's generators 1/φ₂ and 1/φ₂² (φ₂ the plastic number) in 32-bit fixed point.
  static constexpr std::uint32_t kStepA = 3242174889u, kStepB = 2447445413u;
  std::uint32_t a = 0, b = 0;  // the Cranley-Patterson rotation in 32-bit fixed point

  // Point `index`, in [0, 1)².
  Sample2 get(std::uint32_t index) const { return {unit(a + index * kStepA), unit(b + index * kStepB)}; }

  // A 32-bit fixed-point fraction of one as a float in [0, 1): its top 24 bits, through int32
  // (exact below 2²⁴), the conversion vector units have.
  static float unit(std::uint32_t x) { return float(std::int32_t(x >> 8)) * (1.0f / 16777216.0f); }
};

class PixelSampler {
 public:
  PixelSampler() = default;
  PixelSampler(std::uint64_t seed, int x, int y)
      : key_(mix64(seed ^ mix64((std::uint64_t(std::uint32_t(y)) << 32) | std::uint32_t(x)))) {}

  // The 2-D sequence `dimension`.
  SampleStream stream(std::uint32_t dimension) const {
    const std::uint64_t r = mix64(key_ + dimension);
    return {std::uint32_t(r), std::uint32_t(r >> 32)};
  }
  // Point `index` of the 2-D sequence `dimension`, in [0, 1)².
  Sample2 get(std::uint32_t index, std::uint32_t dimension) const { return stream(dimension).get(index); }

 private:
  std::uint64_t key_ = 0;
};

}  // namespace screwmesh::raytrace

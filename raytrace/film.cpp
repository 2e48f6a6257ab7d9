// TileFilm: resolving a tile's samples and lines into 8-bit sRGB.
#include "film.h"

#include <algorithm>
#include <cmath>

namespace screwmesh::raytrace {

namespace {

// Linear [0, 1] to 8-bit sRGB through a table (IEC 61966-2-1).
struct SrgbTable {
  static constexpr int kSize = 4096;
  std::array<std::uint8_t, kSize + 1> value;
  SrgbTable() {
    for (int i = 0; i <= kSize; ++i) {
      const double x = double(i) / kSize;
      const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
      value[std::size_t(i)] = std::uint8_t(std::lround(255.0 * s));
    }
  }
  std::uint8_t operator()(float x) const {
    return value[std::size_t(std::clamp(x, 0.0f, 1.0f) * kSize + 0.5f)];
  }
};

}  // namespace

void TileFilm::resolve(const float* coverage, int samples, const float* line, Image& image) const {
  static const SrgbTable srgb;
  const float inv = 1.0f / float(samples);
  for (int y = y0_; y < y1_; ++y)
    for (int x = x0_; x < x1_; ++x) {
      const float* f = sum_[(y - y0_) * kSize + (x - x0_)].data();
      const float e = coverage[(y - y0_) * (x1_ - x0_) + (x - x0_)];
      // The line over the shaded picture, premultiplied; then back to straight alpha.
      const float a = f[3] * inv * (1 - e) + e;
      std::uint8_t* out = &image.rgba[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4];
      for (int c = 0; c < 3; ++c) {
        const float premultiplied = f[c] * inv * (1 - e) + line[c] * e;
        out[c] = srgb(a > 0 ? premultiplied / a : 0.0f);
      }
      out[3] = std::uint8_t(std::lround(255.0f * std::clamp(a, 0.0f, 1.0f)));
    }
}

}  // namespace screwmesh::raytrace

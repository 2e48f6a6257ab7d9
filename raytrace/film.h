#pragma once
// Internal: TileFilm — one tile's sum of camera samples (linear, premultiplied RGBA), resolved
// with the tile's line coverage into 8-bit sRGB pixels of the image.
#include <array>
#include <cstdint>

#include "screwmesh/raytrace/image.h"

namespace screwmesh::raytrace {

class TileFilm {
 public:
  static constexpr int kSize = 16;  // pixels a side of a tile

  // The tile [x0, x1) × [y0, y1) of the image, at most kSize a side.
  TileFilm(int x0, int y0, int x1, int y1) : x0_(x0), y0_(y0), x1_(x1), y1_(y1) {}

  // Adds one sample's rgba to pixel (x, y) of the image.
  void add(int x, int y, const float* rgba) {
    float* f = sum_[(y - y0_) * kSize + (x - x0_)].data();
    for (int c = 0; c < 4; ++c) f[c] += rgba[c];
  }

  // Writes the tile's pixels: the mean of `samples` samples, with the line colour laid over it
  // by coverage (row by row, (x1 − x0) a row), back to straight alpha.
  void resolve(const float* coverage, int samples, const float* line, Image& image) const;

 private:
  int x0_, y0_, x1_, y1_;
  std::array<std::array<float, 4>, kSize * kSize> sum_{};
};

}  // namespace screwmesh::raytrace

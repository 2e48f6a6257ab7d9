#pragma once
// Image: an 8-bit sRGB picture with straight (not premultiplied) alpha, rows top to bottom; what
// the film resolves to and what write_png stores.
#include <array>
#include <cstdint>
#include <vector>

namespace screwmesh::raytrace {

struct Image {
  int width = 0;
  int height = 0;
  bool has_alpha = false;          // false: alpha is 255 everywhere and the PNG is stored as RGB
  std::vector<std::uint8_t> rgba;  // width × height × 4 bytes

  Image() = default;
  Image(int w, int h, bool alpha)
      : width(w), height(h), has_alpha(alpha), rgba(std::size_t(w) * std::size_t(h) * 4, 0) {}

  // The pixel at column x, row y (0, 0 is the top left) as {r, g, b, a}.
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  // Luminance of the pixel in [0, 1] on the sRGB-encoded values (Rec. 709 weights).
  double luminance(int x, int y) const {
    const auto p = at(x, y);
    return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
  }
  bool operator==(const Image&) const = default;
};

}  // namespace screwmesh::raytrace

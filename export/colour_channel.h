#pragma once
// Private to screwmesh_export: a part's colour as the 8-bit channels PLY and 3MF store.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {

// c in [0, 1] (clamped) to 0..255, rounded to nearest.
inline std::uint8_t colour_channel(double c) { return std::uint8_t(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

// Red, green and blue of a linear RGB colour in [0, 1].
inline std::array<std::uint8_t, 3> colour_channels(const geom::Vec3& rgb) {
  return {colour_channel(rgb.x()), colour_channel(rgb.y()), colour_channel(rgb.z())};
}

}  // namespace screwmesh::export_

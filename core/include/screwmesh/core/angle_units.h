#pragma once
// Angle units: the one spelling of the degree ⇄ radian factors. The JSON speaks degrees (`*_deg`),
// the library radians. Two names, so that a factor's direction is never a guess: a value in
// radians times kDegreesPerRadian is in degrees, a value in degrees times kRadiansPerDegree is in
// radians.
#include <cmath>

namespace screwmesh::core {

inline constexpr double kRadiansPerDegree = M_PI / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / M_PI;

}  // namespace screwmesh::core

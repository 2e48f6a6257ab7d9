#pragma once
// Numbers in messages: short, and the same on every platform (printf, not iostream state).
#include <cstdio>
#include <string>

namespace screwmesh::core {

// x with `digits` significant digits, %g style ("1.2e+03", "0.05"): for sizes and limits.
inline std::string short_number(double x, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

// x in scientific notation with `decimals` digits after the point ("1.00e-12"): for residuals.
inline std::string scientific(double x, int decimals = 2) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*e", decimals, x);
  return text;
}

}  // namespace screwmesh::core

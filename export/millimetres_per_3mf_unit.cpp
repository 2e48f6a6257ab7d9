#include "millimetres_per_3mf_unit.h"

#include <utility>

namespace screwmesh::export_ {

std::optional<double> millimetres_per_3mf_unit(std::string_view unit) {
  static constexpr std::pair<std::string_view, double> kUnits[] = {
      {"micron", 1e-3}, {"millimeter", 1.0}, {"centimeter", 10.0}, {"inch", 25.4}, {"foot", 304.8}, {"meter", 1000.0}};
  for (const auto& [name, mm] : kUnits)
    if (unit == name) return mm;
  return std::nullopt;
}

}  // namespace screwmesh::export_

#pragma once
// Private to screwmesh_export: the length unit of a 3MF model (3MF core specification, 3.4).
#include <optional>
#include <string_view>

namespace screwmesh::export_ {

// Millimetres per unit of a 3MF `unit` attribute (micron, millimeter, centimeter, inch, foot,
// meter); nullopt for any other word.
std::optional<double> millimetres_per_3mf_unit(std::string_view unit);

}  // namespace screwmesh::export_

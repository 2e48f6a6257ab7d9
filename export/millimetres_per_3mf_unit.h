#pragma once
// Private to screwmesh_export: the length unit of a 3MF package, which assimp 5.2's 3MF reader
// ignores (it hands back the file's numbers whatever the unit).
#include <filesystem>
#include <optional>
#include <string_view>

namespace screwmesh::io {

// Millimetres per unit of a 3MF `unit` attribute (3MF core specification, 3.4: micron,
// millimeter, centimeter, inch, foot, meter); nullopt for any other word.
std::optional<double> millimetres_per_3mf_unit(std::string_view unit);

// Millimetres per length unit of the 3MF package at path: the unit attribute of the <model>
// element of its 3D model part (the one _rels/.rels names, else /3D/3dmodel.model), millimetre
// when the attribute is absent. Throws geom::InputError(path, why) when the package or the model
// part cannot be read or the unit is not one of the specification's.
double millimetres_per_3mf_unit(const std::filesystem::path& path);

}  // namespace screwmesh::io

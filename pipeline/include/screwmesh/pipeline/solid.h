#pragma once
// Solid: the solids a job can make (docs/spec.md "solids"), with the names a spec gives them; as
// export::MeshFormat is for the file formats.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace screwmesh::pipeline {

// In spec order: the order docs/spec.md lists them and error messages name them.
enum class Solid {
  cylindroid,
  cylindroid_strings,
  tetrahedron,
  tetrahedron_frame,
  links,
  assembly,
  print,
  clearance_coupon,
  kit,
  mjcf,
};

// Every solid, in spec order.
std::span<const Solid> all_solids();

// The solid's name as a spec spells it: "cylindroid", "cylindroid-strings", "tetrahedron-frame",
// "clearance-coupon", … ; also the name of the part it makes, where it makes one.
std::string_view solid_name(Solid s);

// The inverse of solid_name; nullopt for an unknown name.
std::optional<Solid> parse_solid(std::string_view name);

// Whether `solids` holds s.
bool has_solid(const std::vector<Solid>& solids, Solid s);

}  // namespace screwmesh::pipeline

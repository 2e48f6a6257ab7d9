#pragma once
// The units of the JSON the shapers write (docs/cli.md), declared beside them: for each shape, a
// JSON value of the same shape whose leaves name the unit of the number there ("u", the task's
// length unit; "u/rad"; "1/u"; "°"; "last column u" for a rigid transform's rows; "" for none).
// An array whose elements are alike is declared by one element; a key the declaration omits
// carries its unit in its name, as the contract spells keys (_deg: degrees, _mm: millimetres).
#include <string>

#include <nlohmann/json.hpp>

namespace screwmesh::spec {

// The units of two_screw_cylindroid_json's output (instantaneous pitches: length per radian).
nlohmann::json two_screw_cylindroid_units();
// The units of finite_screw_cylindroid_json's output (finite screws: Parkin pitches, lengths).
nlohmann::json finite_screw_cylindroid_units();
// The units of synthesis_json's output.
nlohmann::json synthesis_units();

// The unit of the value at JSON pointer ptr of a document whose units are `units`, as above:
// array indices walk into the one declared element, a leaf reached before the pointer's end
// holds for everything below it, and an undeclared key falls back to its name's suffix.
std::string unit_at(const nlohmann::json& units, const std::string& ptr);

}  // namespace screwmesh::spec

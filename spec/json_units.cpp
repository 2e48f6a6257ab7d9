#include "screwmesh/spec/json_units.h"

#include <algorithm>

namespace screwmesh::spec {

using nlohmann::json;

namespace {

constexpr const char* kLength = "u";
constexpr const char* kTransform = "last column u";  // rotation rows without unit, translation in u

// to_json(Line), to_json(Screw) (pitch given), displacement_json.
json line_units() { return {{"direction", ""}, {"moment", kLength}}; }
json screw_units(const char* pitch) { return {{"direction", ""}, {"point", kLength}, {"pitch", pitch}}; }
json displacement_units() {
  return {{"direction", ""}, {"point", kLength}, {"translation", kLength}, {"pitch", "u/rad"},
          {"parkin_pitch", kLength}, {"kind", ""}};
}
json nodal_line_units() { return {{"point", kLength}, {"direction", ""}}; }

// The contract's unit suffixes of a key's name.
std::string unit_of_name(const std::string& key, bool under_mm) {
  if (key.ends_with("_deg")) return "°";
  if (key.ends_with("_mm") || under_mm) return "mm";
  return "";
}

bool is_index(const std::string& token) {
  return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

json two_screw_cylindroid_units() {
  return {{"kind", ""},           {"nodal_line", nodal_line_units()},
          {"principal_axes", json::array({screw_units("u/rad")})},
          {"pitch_max", "u/rad"}, {"pitch_min", "u/rad"},
          {"ends", kLength},      {"z0", kLength},
          {"principal_frame", kTransform},
          {"d", kLength},         {"feet", kLength},
          {"generators", json::array({screw_units("u/rad")})}};
}

json finite_screw_cylindroid_units() {
  json generator = screw_units(kLength);
  generator["translation"] = kLength;
  generator["nodal_point"] = kLength;
  return {{"kind", ""},          {"nodal_line", nodal_line_units()},
          {"principal_axes", json::array({screw_units(kLength)})},
          {"pitch_max", kLength}, {"pitch_min", kLength},
          {"ends", kLength},     {"ends_y", kLength},
          {"y_mid", kLength},    {"d", kLength},
          {"h", kLength},        {"basis", {{"alpha_0", screw_units(kLength)}, {"alpha_pi", screw_units(kLength)}}},
          {"sticher_frame", kTransform},
          {"generators", json::array({generator})}};
}

json synthesis_units() {
  const json dyad_lines = {{"fixed_axis", line_units()}, {"moving_axis", line_units()}};
  json dyad = dyad_lines;
  dyad["principal"] = dyad_lines;
  dyad["modified_yu"] = {{"a", kLength}, {"b", kLength}, {"c", kLength}};
  dyad["positions"] = json::array({{{"residual", ""}}});
  dyad["design_residuals"] = {{"rotation", ""}, {"translation", kLength}, {"cylindroid", ""}};
  return {{"dyads", json::array({dyad})},
          {"bennett",
           {{"r", kLength}, {"p", kLength}, {"sin_rho_over_r", "1/u"}, {"sin_xi_over_p", "1/u"},
            {"residuals", {{"crank_lengths", ""}, {"link_lengths", ""}, {"twists", ""}, {"bennett_ratio", ""}}}}},
          {"principal_frame",
           {{"transform", kTransform}, {"nodal_line", nodal_line_units()}, {"pitch_max", kLength},
            {"pitch_min", kLength}, {"z0", kLength}}},
          {"relative_screws", json::array({displacement_units()})},
          {"scale", kLength},
          {"max_residual", kLength},
          {"relative_residual", ""}};
}

std::string unit_at(const json& units, const std::string& ptr) {
  const json* at = &units;
  std::string key;
  bool under_mm = false;
  for (std::size_t start = 1; start <= ptr.size();) {
    const std::size_t end = std::min(ptr.find('/', start), ptr.size());
    const std::string token = ptr.substr(start, end - start);
    start = end + 1;
    if (is_index(token)) {
      if (at && at->is_array() && !at->empty()) at = &(*at)[0];
      continue;
    }
    if (!key.empty() && key.ends_with("_mm")) under_mm = true;
    key = token;
    at = at && at->is_object() && at->contains(token) ? &(*at)[token] : nullptr;
    if (at && at->is_string()) return at->get<std::string>();
  }
  return unit_of_name(key, under_mm);
}

}  // namespace screwmesh::spec

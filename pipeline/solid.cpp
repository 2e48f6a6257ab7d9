#include "screwmesh/pipeline/solid.h"

#include <algorithm>
#include <array>

namespace screwmesh::pipeline {

namespace {
constexpr std::array kSolids = {Solid::cylindroid, Solid::cylindroid_strings, Solid::tetrahedron,
                                Solid::tetrahedron_frame, Solid::links, Solid::assembly, Solid::print,
                                Solid::clearance_coupon, Solid::kit, Solid::mjcf};
}  // namespace

std::span<const Solid> all_solids() { return kSolids; }

std::string_view solid_name(Solid s) {
  switch (s) {
    case Solid::cylindroid: return "cylindroid";
    case Solid::cylindroid_strings: return "cylindroid-strings";
    case Solid::tetrahedron: return "tetrahedron";
    case Solid::tetrahedron_frame: return "tetrahedron-frame";
    case Solid::links: return "links";
    case Solid::assembly: return "assembly";
    case Solid::print: return "print";
    case Solid::clearance_coupon: return "clearance-coupon";
    case Solid::kit: return "kit";
    case Solid::mjcf: return "mjcf";
  }
  return "";  // not reached: every solid is a case above
}

std::optional<Solid> parse_solid(std::string_view name) {
  for (const Solid s : kSolids)
    if (solid_name(s) == name) return s;
  return std::nullopt;
}

bool has_solid(const std::vector<Solid>& solids, Solid s) { return std::find(solids.begin(), solids.end(), s) != solids.end(); }

}  // namespace screwmesh::pipeline

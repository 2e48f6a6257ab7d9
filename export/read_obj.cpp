#include "read_obj.h"

#include <map>
#include <unordered_map>

#include "read_text.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

struct Group {
  std::string name;
  std::string material;  // in effect at its first face
  bool has_material = false;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // into the file's positions
};

struct ObjReading {
  std::vector<geom::Vec3> positions;
  std::vector<Group> groups = {Group{}};
  std::string material;
  std::size_t triangles = 0;
  std::map<std::string, geom::Vec3> colours;  // Kd by material name
};

// The rest of a line after its keyword, trimmed.
std::string rest_of(std::string_view line, std::size_t at) {
  while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
  std::string_view rest = line.substr(at);
  while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
  return std::string(rest);
}

void read_mtl(std::string_view text, std::map<std::string, geom::Vec3>& colours) {
  std::string current;
  for (std::size_t at = 0; at < text.size();) {
    const std::string_view line = next_line(text, at);
    std::size_t w = 0;
    const std::string_view keyword = next_word(line, w, false);
    if (keyword == "newmtl") current = rest_of(line, w);
    if (keyword != "Kd") continue;
    double c[3];
    bool ok = true;
    for (double& x : c) {
      const auto v = parse_float_number(next_word(line, w, false));
      ok = ok && v;
      x = v.value_or(0);
    }
    if (ok) colours[current] = geom::Vec3(c[0], c[1], c[2]);  // a malformed Kd leaves the part grey
  }
}

std::uint32_t corner_index(std::string_view corner, std::size_t n, std::size_t line, const std::string& where) {
  const auto v = parse_integer(corner.substr(0, corner.find('/')));
  const auto count = std::int64_t(n);
  const std::int64_t i = !v ? 0 : *v < 0 ? count + *v : *v - 1;
  if (!v || *v == 0 || i < 0 || i >= count)
    throw core::InputError(where, "OBJ line " + std::to_string(line) + ": vertex index '" +
                                      std::string(corner.substr(0, 40)) + "' out of range (" + std::to_string(n) +
                                      " positions so far; 1 … n, or −1 … −n from the last)");
  return std::uint32_t(i);
}

void read_face(std::string_view line, std::size_t w, std::size_t n, ObjReading& r, const ReadLimits& limits,
               const std::string& where) {
  Group& g = r.groups.back();
  std::uint32_t first = 0, previous = 0;
  int corners = 0;
  for (std::string_view c = next_word(line, w, false); !c.empty(); c = next_word(line, w, false), ++corners) {
    const std::uint32_t i = corner_index(c, r.positions.size(), n, where);
    if (corners == 0) first = i;
    if (corners >= 2) {
      check_budget(r.triangles, 1, limits.triangles, "triangles", where);
      g.triangles.push_back({first, previous, i});
      ++r.triangles;
    }
    previous = i;
  }
  if (corners >= 3 && !g.has_material) g.material = r.material, g.has_material = true;
}

void read_line(std::string_view line, std::size_t n, ObjReading& r, const std::string& where, const ReadLimits& limits,
               const ReadBeside& beside) {
  std::size_t w = 0;
  const std::string_view keyword = next_word(line, w, false);
  if (keyword == "v") {
    double c[3];
    for (double& x : c) {
      const auto v = parse_float_number(next_word(line, w, false));
      if (!v) throw core::InputError(where, "OBJ line " + std::to_string(n) + ": a coordinate is not a finite number");
      x = *v;
    }
    check_budget(r.positions.size(), 1, limits.vertices, "vertices", where);
    r.positions.emplace_back(c[0], c[1], c[2]);
  } else if (keyword == "f") {
    read_face(line, w, n, r, limits, where);
  } else if (keyword == "o" || keyword == "g") {
    const std::string name = rest_of(line, w);
    if (r.groups.back().triangles.empty()) r.groups.back().name = name;  // "o x" then "g x": one part
    else if (name != r.groups.back().name) r.groups.push_back(Group{name, {}, false, {}});
  } else if (keyword == "usemtl") {
    r.material = rest_of(line, w);
  } else if (keyword == "mtllib") {
    for (std::string_view file = next_word(line, w, false); !file.empty(); file = next_word(line, w, false))
      if (const auto text = beside(std::string(file))) read_mtl(*text, r.colours);
  }
}

// The group as a part of its own: only the positions its triangles use, in first-use order.
core::Part part_of(const Group& g, const ObjReading& r) {
  core::Part part;
  part.name = g.name;
  if (const auto c = r.colours.find(g.material); g.has_material && c != r.colours.end()) part.color = c->second;
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  for (const auto& t : g.triangles) {
    std::array<std::uint32_t, 3> mapped;
    for (int k = 0; k < 3; ++k) {
      const auto [it, fresh] = local.try_emplace(t[k], std::uint32_t(part.mesh.vertices.size()));
      if (fresh) part.mesh.vertices.push_back(r.positions[t[k]]);
      mapped[k] = it->second;
    }
    part.mesh.triangles.push_back(mapped);
  }
  return part;
}

}  // namespace

std::vector<core::Part> read_obj(std::string_view text, const std::string& where, const ReadLimits& limits,
                                 const ReadBeside& beside) {
  ObjReading r;
  for (std::size_t at = 0, n = 1; at < text.size(); ++n) read_line(next_line(text, at), n, r, where, limits, beside);
  std::vector<core::Part> parts;
  for (const Group& g : r.groups)
    if (!g.triangles.empty()) parts.push_back(part_of(g, r));
  return parts;
}

}  // namespace screwmesh::export_

#include "read_3mf.h"

#include <algorithm>
#include <map>
#include <optional>

#include "read_zip_entry.h"
#include "threemf_model.h"
#include "xml_elements.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

// 3MF core specification 3.2: the package relationship that names the 3D model part.
constexpr std::string_view kModelRelationship = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";
constexpr int kMaxNesting = 32;  // components within components

// The target of the package's first 3D model relationship, its leading slashes dropped.
class ModelRelationship final : public XmlHandler {
 public:
  void start(std::string_view name, const XmlAttributes& a) override {
    if (name != "Relationship" || a["Type"] != kModelRelationship) return;
    if (const auto t = a["Target"]) target_ = std::string(t->substr(std::min(t->find_first_not_of('/'), t->size())));
  }
  void end(std::string_view) override {}
  bool wants_more() const override { return !target_; }
  const std::optional<std::string>& target() const { return target_; }

 private:
  std::optional<std::string> target_;
};

// The zip entry name of the 3D model part: the target of the package's 3D model relationship.
std::string model_part_name(ZipInMemory& zip, std::uint64_t& budget, const std::string& where) {
  const auto rels = zip.read("_rels/.rels", budget);
  if (!rels) return "3D/3dmodel.model";
  ModelRelationship r;
  if (const auto why = stream_xml(*rels, r)) throw core::InputError(where, "3MF relationships (_rels/.rels): " + *why);
  return r.target().value_or("3D/3dmodel.model");
}

// Instancing the objects: triangle and vertex counts per object with its components (memoised),
// so that a package that instances an object 2^30 times is refused before any copy is made.
class Instancer {
 public:
  Instancer(const ThreeMfModel& m, const std::string& where, const ReadLimits& limits)
      : model_(m), where_(where), limits_(limits) {}

  const ThreeMfObject& object(std::uint64_t id) const {
    const auto it = model_.objects.find(id);
    if (it == model_.objects.end()) throw core::InputError(where_, "3MF model: no object with id " + std::to_string(id));
    return it->second;
  }

  // Triangles of object id with its components, capped at limit + 1; refuses loops and nesting.
  std::uint64_t triangles(std::uint64_t id, int depth = 0) {
    if (depth > kMaxNesting) throw core::InputError(where_, "3MF model: components nested deeper than " + std::to_string(kMaxNesting) + " (or a loop) at object " + std::to_string(id));
    if (const auto it = counted_.find(id); it != counted_.end()) return it->second;
    const ThreeMfObject& o = object(id);
    std::uint64_t n = o.mesh.triangles.size() + o.mesh.vertices.size();  // vertices too: both are copied
    for (const auto& c : o.components) n = std::min<std::uint64_t>(n + triangles(c.object, depth + 1), cap());
    return counted_[id] = n;
  }

  // Appends object id's mesh and its components', carried by `to`, into part (model units → mm).
  void append(std::uint64_t id, const geom::Mat4& to, core::TriangleMesh& out, int depth = 0) const {
    const ThreeMfObject& o = object(id);
    const auto base = std::uint32_t(out.vertices.size());
    for (const geom::Vec3& v : o.mesh.vertices) out.vertices.push_back((to * v.homogeneous()).head<3>() * model_.millimetres_per_unit);
    for (const auto& t : o.mesh.triangles) out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    for (const auto& c : o.components) append(c.object, to * c.transform, out, depth + 1);
  }

  std::uint64_t cap() const { return std::uint64_t(limits_.triangles) + limits_.vertices + 1; }

 private:
  const ThreeMfModel& model_;
  const std::string& where_;
  const ReadLimits& limits_;
  std::map<std::uint64_t, std::uint64_t> counted_;
};

geom::Vec3 colour_of(const ThreeMfModel& m, const ThreeMfObject& o) {
  const auto group = m.colours.find(std::uint64_t(o.pid));
  if (o.pid < 0 || group == m.colours.end() || o.pindex < 0 || std::size_t(o.pindex) >= group->second.size())
    return core::Part{}.color;
  return group->second[std::size_t(o.pindex)];
}

}  // namespace

std::vector<core::Part> read_3mf(std::string_view bytes, const std::string& where, const ReadLimits& limits) {
  ZipInMemory zip(bytes, where);
  std::uint64_t budget = limits.inflated_bytes;
  const std::string part_name = model_part_name(zip, budget, where);
  const auto text = zip.read(part_name, budget);
  if (!text) throw core::InputError(where, "the 3MF package has no model part '" + part_name + "'");
  const ThreeMfModel model = parse_3mf_model(*text, where, limits);
  Instancer instancer(model, where, limits);
  std::uint64_t total = 0;
  for (const auto& item : model.build) {
    total = std::min(total + instancer.triangles(item.object), instancer.cap());
    check_budget(0, total, std::uint64_t(limits.triangles) + limits.vertices, "triangles and vertices in the build", where);
  }
  std::vector<core::Part> parts;
  for (const auto& item : model.build) {
    const ThreeMfObject& o = instancer.object(item.object);
    core::Part part;
    part.name = o.name.empty() ? "object " + std::to_string(item.object) : o.name;
    part.color = colour_of(model, o);
    instancer.append(item.object, item.transform, part.mesh);
    if (!part.mesh.empty()) parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace screwmesh::export_

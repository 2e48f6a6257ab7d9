#include "screwmesh/spec/read_task.h"

#include <iterator>
#include <variant>

#include "screwmesh/core/error.h"

namespace screwmesh::spec {

pipeline::PositionsTask read_positions(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) throw core::InputError(path, "expected an array of 3 transforms");
  pipeline::PositionsTask t;
  for (std::size_t i = 0; i < 3; ++i) t.positions[i] = read_transform(j[i], index_path(path, i));
  return t;
}

pipeline::RelativeScrewsTask read_relative_screws(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2)
    throw core::InputError(path, "expected an array of 2 displacements (S12, S13)");
  return {read_displacement(j[0], index_path(path, 0)), read_displacement(j[1], index_path(path, 1))};
}

pipeline::LineDisplacementTask read_line_displacement(const json& j, const std::string& p) {
  check_keys(j, p, {"g1", "v1", "g2", "v2"});
  // in order, so that the first bad field is the one named
  pipeline::LineDisplacementTask t;
  t.g1 = read_unit_vec3(require(j, p, "g1"), child_path(p, "g1"));
  t.v1 = read_vec3(require(j, p, "v1"), child_path(p, "v1"));
  t.g2 = read_unit_vec3(require(j, p, "g2"), child_path(p, "g2"));
  t.v2 = read_vec3(require(j, p, "v2"), child_path(p, "v2"));
  return t;
}

pipeline::ScrewsTask read_screws(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw core::InputError(path, "expected an array of two screws");
  pipeline::ScrewsTask t;
  for (std::size_t i = 0; i < 2; ++i) t.screws[i] = read_screw(j[i], index_path(path, i));  // in order
  return t;
}

namespace {
using TaskReader = pipeline::Task (*)(const json&, const std::string&);
template <auto Read>
pipeline::Task as_task(const json& j, const std::string& path) { return Read(j, path); }
// In the order of the pipeline::Task variant, whose kinds name them.
constexpr TaskReader kReaders[] = {as_task<read_positions>, as_task<read_relative_screws>,
                                   as_task<read_line_displacement>, as_task<read_screws>};
static_assert(std::size(kReaders) == std::variant_size_v<pipeline::Task>);
}  // namespace

pipeline::Task read_task(const std::string& kind, const json& j, const std::string& path) {
  if (const pipeline::TaskKind* k = pipeline::find_task_kind(kind))
    return kReaders[std::size_t(k - pipeline::task_kinds().data())](j, path);
  throw core::InputError(path, "unknown task kind \"" + kind + "\"");
}

}  // namespace screwmesh::spec

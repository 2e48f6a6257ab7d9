#pragma once
// InputError: bad user input, reported as one line naming the offending field (exit code 2).
#include <stdexcept>
#include <string>

namespace screwmesh::geom {

struct InputError : std::runtime_error {
  // field: the JSON path of the offending value (e.g. "positions[1]"); what: why it is refused.
  InputError(const std::string& field, const std::string& what)
      : std::runtime_error(field.empty() ? what : field + ": " + what), field_path(field) {}
  std::string field_path;
};

}  // namespace screwmesh::geom

#pragma once
// InputError: bad user input, reported as one line naming the offending field (exit code 2).
#include <stdexcept>
#include <string>

namespace screwmesh::geom {

struct InputError : std::runtime_error {
  // field: the JSON path of the offending value (e.g. "positions[1]"), or empty when the caller
  // knows it better; reason: why it is refused. what() is "field: reason".
  InputError(const std::string& field, const std::string& reason)
      : std::runtime_error(field.empty() ? reason : field + ": " + reason), field_path(field), reason(reason) {}
  std::string field_path;
  std::string reason;
};

}  // namespace screwmesh::geom

#pragma once
// InputError: the one error vocabulary for bad input, reported as one line "field: reason"
// (exit code 2). Library code names its own argument (e.g. "radius", "positions[1]", a file
// path); only the command-line layer turns that into the path of the spec's JSON value.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace screwmesh::core {

struct InputError : std::runtime_error {
  // field: the argument (library) or JSON path (cli) of the offending value, or empty when the
  // caller knows it better; reason: why it is refused. what() is "field: reason".
  InputError(const std::string& field, const std::string& reason)
      : std::runtime_error(field.empty() ? reason : field + ": " + reason), field_path(field), reason(reason) {}
  std::string field_path;
  std::string reason;
};

// The name of element i of an argument or JSON array: element("positions", 2) is "positions[2]".
// The one spelling of an index in a message.
inline std::string element(const std::string& name, std::size_t i) { return name + "[" + std::to_string(i) + "]"; }

}  // namespace screwmesh::core

#pragma once
// JSON ⇄ Python for the module: a call's arguments become the JSON the subcommands read, so that
// the checks and the names in their errors are the command line's; their JSON becomes plain
// Python values, so that a result is json.loads of what the subcommand prints.
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace screwmesh::python {

using nlohmann::json;
namespace py = pybind11;

// value as JSON: None, bool, int, float, str, dict (str keys), list, tuple, and NumPy arrays and
// scalars (through tolist()); anything else is core::InputError(path, ...), path naming the
// element ("positions[1][0][3]").
json from_python(py::handle value, const std::string& path);

// j as Python: dict, list, float, int, str, bool, None.
py::object to_python(const json& j);

}  // namespace screwmesh::python

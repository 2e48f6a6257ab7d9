#pragma once
// The module's exceptions: screwmesh.InputError (a ValueError) for core::InputError, carrying the
// argument it names as `argument` and the reason as `reason`, and screwmesh.InvalidMeshError (a
// RuntimeError) for a solid that fails its check (the command line's exit 2 and 3).
#include <pybind11/pybind11.h>

namespace screwmesh::python {

namespace py = pybind11;

// Adds InputError and InvalidMeshError to m and translates the C++ exceptions into them.
void register_errors(py::module_& m);

}  // namespace screwmesh::python

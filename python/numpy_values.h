#pragma once
// Mesh files and figures as NumPy arrays, for the module's read_mesh and read_image.
#include <filesystem>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace screwmesh::python {

namespace py = pybind11;

// The parts of a mesh file (export_::import_parts: any format the tool writes, millimetres, +Z up)
// as [{"name": str, "color": (r, g, b) linear in [0, 1], "vertices": float64 (n, 3) mm,
// "triangles": uint32 (m, 3), counter-clockwise seen from outside}].
py::list read_mesh(const std::filesystem::path& path);

// A PNG figure as a uint8 array (height, width, 3), or (height, width, 4) when it has alpha.
py::array read_image(const std::filesystem::path& path);

}  // namespace screwmesh::python

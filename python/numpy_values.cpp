#include "numpy_values.h"

#include <cstring>
#include <vector>

#include "screwmesh/core/part.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/raytrace/png.h"

namespace screwmesh::python {

namespace {

py::array_t<double> vertex_array(const core::TriangleMesh& m) {
  py::array_t<double> a({py::ssize_t(m.vertices.size()), py::ssize_t(3)});
  auto v = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    for (py::ssize_t k = 0; k < 3; ++k) v(i, k) = m.vertices[std::size_t(i)][k];
  return a;
}

py::array_t<std::uint32_t> triangle_array(const core::TriangleMesh& m) {
  py::array_t<std::uint32_t> a({py::ssize_t(m.triangles.size()), py::ssize_t(3)});
  if (!m.triangles.empty()) std::memcpy(a.mutable_data(), m.triangles.data(), m.triangles.size() * sizeof m.triangles[0]);
  return a;
}

}  // namespace

py::list read_mesh(const std::filesystem::path& path) {
  std::vector<core::Part> parts;
  {
    py::gil_scoped_release release;
    parts = export_::import_parts(path);
  }
  py::list out;
  for (const core::Part& p : parts) {
    py::dict d;
    d["name"] = p.name;
    d["color"] = py::make_tuple(p.color.x(), p.color.y(), p.color.z());
    d["vertices"] = vertex_array(p.mesh);
    d["triangles"] = triangle_array(p.mesh);
    out.append(d);
  }
  return out;
}

py::array read_image(const std::filesystem::path& path) {
  raytrace::Image image;
  {
    py::gil_scoped_release release;
    image = raytrace::read_png(path);
  }
  const py::ssize_t channels = image.has_alpha ? 4 : 3;
  py::array_t<std::uint8_t> a({py::ssize_t(image.height), py::ssize_t(image.width), channels});
  std::uint8_t* out = a.mutable_data();
  const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t i = 0; i < pixels; ++i)
    for (std::size_t c = 0; c < std::size_t(channels); ++c) out[i * std::size_t(channels) + c] = image.rgba[i * 4 + c];
  return a;
}

}  // namespace screwmesh::python

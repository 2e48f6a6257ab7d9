// screwmesh._core: the library in Python (docs/python.md). Each function turns its arguments into
// the JSON its subcommand reads (json_python.h), calls the same library function that command
// does with the GIL released, and returns that function's JSON as Python values: the same keys,
// units and numbers as the command's output, and its errors (screwmesh.InputError naming the
// argument as the command line's message names the field).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <initializer_list>
#include <utility>
#include <vector>

#include "json_python.h"
#include "numpy_values.h"
#include "python_errors.h"
#include "run_in_process.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/spec/check_json.h"
#include "screwmesh/spec/cylindroid_json.h"
#include "screwmesh/spec/screw_json.h"
#include "screwmesh/spec/synthesis_json.h"

namespace screwmesh::python {

namespace {

using Keyword = std::pair<const char*, py::handle>;

// {name: value} of the keywords given (not None), as the subcommand's input.
json input_of(std::initializer_list<Keyword> keywords) {
  json in = json::object();
  for (const auto& [name, value] : keywords)
    if (!value.is_none()) in[name] = from_python(value, name);
  return in;
}

// compute(in) with the GIL released, as Python values.
py::object computed(json (*compute)(const json&), const json& in) {
  json out;
  {
    py::gil_scoped_release release;
    out = compute(in);
  }
  return to_python(out);
}

py::object synthesize(py::handle positions, py::handle relative_screws) {
  return computed(spec::compute_synth, input_of({{"positions", positions}, {"relative_screws", relative_screws}}));
}

// Python spells the contract's "from" from_ (a keyword); errors name it so.
py::object screw(py::handle transform, py::handle from, py::handle to) {
  const json in = input_of({{"transform", transform}, {"from", from}, {"to", to}});
  try {
    return computed(spec::compute_screw, in);
  } catch (const core::InputError& e) {
    if (e.field_path.rfind("from", 0) != 0) throw;
    throw core::InputError("from_" + e.field_path.substr(4), e.reason);
  }
}

py::object cylindroid(py::handle line_displacement, py::handle screws, py::handle alphas, py::handle samples,
                      py::handle combine) {
  return computed(spec::compute_cylindroid, input_of({{"line_displacement", line_displacement},
                                                     {"screws", screws},
                                                     {"alphas", alphas},
                                                     {"samples", samples},
                                                     {"combine", combine}}));
}

py::object run(py::handle spec, const std::filesystem::path& out, int threads) {
  if (!PyDict_Check(spec.ptr())) throw core::InputError("spec", "expected a dict (the job spec, docs/spec.md)");
  const json s = from_python(spec, "");
  json manifest;
  {
    py::gil_scoped_release release;
    manifest = run_in_process(s, out.string(), threads);
  }
  return to_python(manifest);
}

py::object report(py::handle spec) {
  if (!PyDict_Check(spec.ptr())) throw core::InputError("spec", "expected a dict (the job spec, docs/spec.md)");
  return computed(report_of_spec, from_python(spec, ""));
}

// One path or a list of them; the meshes are read before any is checked, as `check` does.
py::object check(py::handle paths, bool print) {
  std::vector<std::string> files;
  const py::object fspath = py::module_::import("os").attr("fspath");
  if (PyUnicode_Check(paths.ptr()) || py::hasattr(paths, "__fspath__")) files.push_back(py::str(fspath(paths)));
  else
    for (py::handle p : paths) files.push_back(py::str(fspath(p)));
  json out;
  {
    py::gil_scoped_release release;
    std::vector<core::TriangleMesh> meshes;
    for (const std::string& f : files) meshes.push_back(export_::import_mesh(f));
    out = spec::check_json(meshes, files, print);
  }
  return to_python(out);
}

}  // namespace

}  // namespace screwmesh::python

PYBIND11_MODULE(_core, m) {
  using namespace screwmesh::python;
  using py::arg;
  m.doc() = "screwmesh's library: finite screws, cylindroids, three-position RR synthesis, the Bennett linkage, "
            "its printed links, mesh files and figures (docs/python.md).";
  register_errors(m);
  const py::none none;
  m.def("synthesize", &synthesize, arg("positions") = none, arg("relative_screws") = none,
        "Three-position RR synthesis from positions (three 4×4 transforms) or relative_screws (two "
        "displacements, 1→2 and 1→3): the `synth` subcommand's output as a dict (dyads, bennett, "
        "principal_frame, relative_screws, scale, max_residual, relative_residual).");
  m.def("screw", &screw, arg("transform") = none, py::kw_only(), arg("from_") = none, arg("to") = none,
        "The finite screw (Chasles) of a 4×4 transform, or of the displacement to·from_⁻¹: the `screw` "
        "subcommand's output (direction, point, angle_deg, translation, pitch, parkin_pitch, kind).");
  m.def("cylindroid", &cylindroid, py::kw_only(), arg("line_displacement") = none, arg("screws") = none,
        arg("alphas") = none, arg("samples") = none, arg("combine") = none,
        "The cylindroid of a line displacement {g1, v1, g2, v2} (Ramahi-Tokad) or of two screws (Perez "
        "Gracia ch. 3): the `cylindroid` subcommand's output.");
  m.def("run", &run, arg("spec"), arg("out"), arg("threads") = 0,
        "The main job of a spec dict (docs/spec.md) into the folder out, as `screwmesh run SPEC --out OUT`: "
        "returns manifest.json as a dict. threads > 0 caps the threads (--threads).");
  m.def("report", &report, arg("spec"),
        "report.json of the run of spec, computed without writing a file: the synthesis, the assembly "
        "(link design, certificate), the print's printability analysis, the kit.");
  m.def("check", &check, arg("paths"), arg("print") = false,
        "Validity of mesh files (any format the tool writes), with print=True their printability: the "
        "`check` subcommand's \"files\" list.");
  m.def("read_mesh", &read_mesh, arg("path"),
        "The parts of a mesh file: [{name, color, vertices (n, 3) float64 mm, triangles (m, 3) uint32}].");
  m.def("read_image", &read_image, arg("path"), "A PNG figure as a uint8 array (height, width, 3 or 4).");
}

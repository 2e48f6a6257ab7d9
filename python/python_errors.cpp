#include "python_errors.h"

#include "screwmesh/core/error.h"

namespace screwmesh::python {

namespace {

// Owned by the module (m.attr keeps them alive): the translator runs only while it is loaded.
PyObject* input_error = nullptr;
PyObject* invalid_mesh_error = nullptr;

// Raises InputError(what) with .argument and .reason set.
void raise_input_error(const core::InputError& e) {
  py::object error = py::reinterpret_borrow<py::object>(input_error)(e.what());
  error.attr("argument") = e.field_path;
  error.attr("reason") = e.reason;
  PyErr_SetObject(input_error, error.ptr());
}

}  // namespace

void register_errors(py::module_& m) {
  const py::dict input_doc;
  input_doc["__doc__"] = "Bad input: `argument` names it as the command line's message does (positions[1], "
                         "task.relative_screws[0].angle_deg), `reason` says why; str() is 'argument: reason'.";
  input_doc["argument"] = "";
  input_doc["reason"] = "";
  input_error = PyErr_NewException("screwmesh.InputError", PyExc_ValueError, input_doc.ptr());
  m.attr("InputError") = py::reinterpret_steal<py::object>(input_error);
  invalid_mesh_error = PyErr_NewExceptionWithDoc(
      "screwmesh.InvalidMeshError", "A solid the tool made fails its validity check (the command line's exit 3).",
      PyExc_RuntimeError, nullptr);
  m.attr("InvalidMeshError") = py::reinterpret_steal<py::object>(invalid_mesh_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      raise_input_error(e);
    } catch (const core::InvalidMeshError& e) {
      PyErr_SetString(invalid_mesh_error, e.what());
    }
  });
}

}  // namespace screwmesh::python

#include "json_python.h"

#include <cmath>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/core/error.h"

namespace screwmesh::python {

namespace {

// Deeper values are refused: the readers recurse, and no input of the contract nests past 8.
constexpr int kMaxDepth = 256;

// Where a value sits, spelt only when an error names it: converting a call's arguments builds
// no path string.
struct Where {
  const Where* parent;
  const std::string* key;  // an object's member, or
  std::size_t index;       // an array's element when key is null
  int depth;

  std::string path() const {
    if (!parent) return *key;
    return key ? spec::child_path(parent->path(), *key) : spec::index_path(parent->path(), index);
  }
};

std::string type_name(py::handle value) { return py::str(value.get_type().attr("__name__")); }

json convert(py::handle value, const Where& at);

json sequence(py::handle value, const Where& at) {
  json out = json::array();
  std::size_t i = 0;
  for (py::handle item : value) {
    out.push_back(convert(item, Where{&at, nullptr, i, at.depth + 1}));
    ++i;
  }
  return out;
}

json object(py::handle value, const Where& at) {
  json out = json::object();
  for (auto [key, item] : py::reinterpret_borrow<py::dict>(value)) {
    if (!PyUnicode_Check(key.ptr())) throw core::InputError(at.path(), "keys must be strings, not " + type_name(key));
    const std::string name = key.cast<std::string>();
    out[name] = convert(item, Where{&at, &name, 0, at.depth + 1});
  }
  return out;
}

// An int as JSON's integer, or as a double when it does not fit in 64 bits (read_number then
// judges its magnitude, as it would the same digits in a file).
json integer(py::handle value) {
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow == 0) return i;
  const double x = PyLong_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred()) {  // past a double's range: as infinite, which is refused
    PyErr_Clear();
    return overflow > 0 ? HUGE_VAL : -HUGE_VAL;
  }
  return x;
}

json convert(py::handle value, const Where& at) {
  if (at.depth > kMaxDepth) throw core::InputError(at.path(), "nested deeper than " + std::to_string(kMaxDepth));
  PyObject* p = value.ptr();
  if (p == Py_None) return nullptr;
  if (PyBool_Check(p)) return p == Py_True;
  if (PyLong_Check(p)) return integer(value);
  if (PyFloat_Check(p)) return PyFloat_AS_DOUBLE(p);
  if (PyUnicode_Check(p)) return value.cast<std::string>();
  if (PyDict_Check(p)) return object(value, at);
  if (PyList_Check(p) || PyTuple_Check(p)) return sequence(value, at);
  // NumPy arrays and scalars (float64 is a float already; int64, float32, bool_ are not).
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) return convert(value.attr("tolist")(), at);
  throw core::InputError(at.path(), "expected a JSON value (None, bool, number, str, list, dict or NumPy array), not " +
                                        type_name(value));
}

}  // namespace

json from_python(py::handle value, const std::string& path) { return convert(value, Where{nullptr, &path, 0, 0}); }

py::object to_python(const json& j) {
  switch (j.type()) {
    case json::value_t::object: {
      py::dict d;
      for (const auto& [key, item] : j.items()) d[py::str(key)] = to_python(item);
      return d;
    }
    case json::value_t::array: {
      py::list l(j.size());
      std::size_t i = 0;
      for (const json& item : j) l[i++] = to_python(item);
      return l;
    }
    case json::value_t::number_float: return py::float_(j.get<double>());
    case json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::string: return py::str(j.get_ref<const std::string&>());
    default: return py::none();
  }
}

}  // namespace screwmesh::python

#pragma once
// The error vocabulary, as Manifold's one Error enum: every failure a library call reports is a
// core::Error of one ErrorKind, and exit_code() is the one map from a failure to the command
// line's exit code (docs/cli.md). The three kinds a caller tells apart in a catch have a type of
// their own here (InputError also names the field), so that a catch reads as what it handles;
// the rest is Error with its kind.
#include <cstddef>
#include <exception>
#include <stdexcept>
#include <string>

namespace screwmesh::core {

// What went wrong, as far as the user needs to know: it decides the exit code.
enum class ErrorKind {
  bad_input,     // the input is refused; the message names the field (exit 2)
  invalid_mesh,  // a solid the tool made fails its validity check, or links interpenetrate (exit 3)
  output,        // a file could not be written or moved into place (exit 1)
  internal,      // a geometry kernel (CGAL, OpenCASCADE, Embree) could not do what was asked, or
                 // anything else the library did not foresee; any exception that is no Error (exit 1)
};

// A failure of one kind; what() is the one-line message without the "screwmesh: error: " prefix.
struct Error : std::runtime_error {
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind(kind) {}
  ErrorKind kind;
};

// Bad input, reported as one line "field: reason". Library code names its own argument (e.g.
// "radius", "positions[1]", a file path); only the spec reader turns that into the path of the
// spec's JSON value.
struct InputError : Error {
  // field: the argument (library) or JSON path (spec) of the offending value, or empty when the
  // caller knows it better; reason: why it is refused. what() is "field: reason".
  InputError(const std::string& field, const std::string& reason)
      : Error(ErrorKind::bad_input, field.empty() ? reason : field + ": " + reason), field_path(field), reason(reason) {}
  std::string field_path;
  std::string reason;
};

// A solid the tool made fails the validity check, or the links would interpenetrate at the asked
// angle: an error, never a warning.
struct InvalidMeshError : Error {
  explicit InvalidMeshError(const std::string& what) : Error(ErrorKind::invalid_mesh, what) {}
};

// A file could not be written: an I/O failure, a full disk, a missing directory, or a part that
// no valid file can hold (non-finite coordinates, zero-area triangles, duplicate names).
struct OutputError : Error {
  explicit OutputError(const std::string& what) : Error(ErrorKind::output, what) {}
};

// The exit code of a kind (docs/cli.md): 2 bad input, 3 an invalid mesh, 1 the rest.
int exit_code(ErrorKind kind);

// The exit code of any failure: its kind's for an Error, internal's for any other exception (a
// std::bad_alloc, a filesystem_error, a JSON library's error).
int exit_code(const std::exception& e);

// A message as the one error line shows it: never empty (a stand-in naming the exit code's
// meaning), never two lines (line breaks become spaces).
std::string one_line(std::string what, int exit_code);

// The name of element i of an argument or JSON array: element("positions", 2) is "positions[2]".
// The one spelling of an index in a message.
inline std::string element(const std::string& name, std::size_t i) { return name + "[" + std::to_string(i) + "]"; }

}  // namespace screwmesh::core

#pragma once
// ExportError: a mesh file could not be written (I/O failure, or a part that no valid file can
// hold: non-finite coordinates, zero-area triangles, duplicate names). Exit code 1.
#include <stdexcept>
#include <string>

namespace screwmesh::export_ {

struct ExportError : std::runtime_error {
  explicit ExportError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace screwmesh::export_

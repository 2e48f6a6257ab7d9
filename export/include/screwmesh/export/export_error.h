#pragma once
// ExportError: a mesh file could not be written (I/O failure, or a part that no valid file can
// hold: non-finite coordinates, zero-area triangles, duplicate names). Exit code 1.
#include <string>

#include "screwmesh/core/atomic_output.h"

namespace screwmesh::export_ {

// An OutputError: the caller that handles a failed write handles this one too.
struct ExportError : core::OutputError {
  explicit ExportError(const std::string& what) : core::OutputError(what) {}
};

}  // namespace screwmesh::export_

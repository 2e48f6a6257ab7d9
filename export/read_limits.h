#pragma once
// Private to screwmesh_export: the bounds every mesh reader keeps, so that no file, however it
// lies about its counts, makes `check` allocate or work without bound (issue 19).
#include <cstddef>
#include <cstdint>
#include <string>

#include "screwmesh/export/import_mesh.h"
#include "screwmesh/core/error.h"

namespace screwmesh::export_ {

// What a reader accepts at most. The defaults are the documented limits (docs/file_formats.md,
// "Reading"); the fuzz target passes smaller ones so that a 30 s run stays within its memory.
struct ReadLimits {
  std::uint64_t file_bytes = kMaxMeshFileBytes;            // a mesh file (and an OBJ's .mtl)
  std::uint64_t inflated_bytes = std::uint64_t(512) << 20;  // all the 3MF entries read, inflated
  std::size_t triangles = std::size_t(1) << 25;           // in the file, after fans and instances
  std::size_t vertices = std::size_t(1) << 25;            // in the file, before welding
};

// Throws InputError(where, ...) unless `have + more <= limit`: `what` names the counted thing
// ("triangles"), so the message names the limit that was reached.
inline void check_budget(std::size_t have, std::uint64_t more, std::uint64_t limit, const char* what,
                         const std::string& where) {
  if (more > limit || have > limit - more)
    throw core::InputError(where, "more than " + std::to_string(limit) + " " + what + " (the reading limit)");
}

// Throws InputError(where, what + ": needs N bytes, M left") unless count records of at least
// `each` bytes fit in the `left` bytes that follow: a count is checked before memory is reserved.
inline void check_fits(std::uint64_t count, std::uint64_t each, std::uint64_t left, const std::string& what,
                       const std::string& where) {
  if (each > 0 && count > left / each)
    throw core::InputError(where, what + ": " + std::to_string(count) + " records of " + std::to_string(each) +
                                      " bytes do not fit in the " + std::to_string(left) + " bytes left");
}

}  // namespace screwmesh::export_

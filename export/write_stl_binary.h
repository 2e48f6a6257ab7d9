#pragma once
// Private to screwmesh_export: binary STL written directly, not through assimp. A binary STL is an
// 80-byte header, a facet count and 50-byte facet records. assimp's stlb path (a deep copy of the
// scene, post-processing, a stringstream fed 4 bytes at a time, then copied into the file) cost
// 60-70 ms of CPU for 200k facets where writing the records costs 2-3 ms (bench_export.cpp), and
// its facet normals are averages of vertex normals (docs/dependencies.md); the record is simple enough to
// write here and its every field is tested (test_stl_facet_normals.cpp).
#include <cstddef>
#include <filesystem>
#include <span>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// Writes the union of parts (names already checked) to `file` as one binary STL, lengths in
// millimetres, little-endian: per facet the normal of its corners as stored, the corners (float),
// attribute 0. Each triangle is judged as it is written (StoredMesh): one repeating an index
// is dropped, one no file can hold throws core::OutputError, as does a part left without a facet, more
// than 2^32 − 1 facets, or an I/O failure; the caller removes `file` then (AtomicOutput).
// Messages name `shown`, the final path. Returns the number of facets written.
std::size_t write_stl_binary(std::span<const core::Part> parts, const std::filesystem::path& file,
                             const std::filesystem::path& shown);

}  // namespace screwmesh::export_

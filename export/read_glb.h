#pragma once
// Private to screwmesh_export: glTF binary (.glb) files read from their bytes.
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The parts of a glb: one per node that holds a mesh, reached from the default scene's roots
// (every parentless node when there is no scene), named after the node (else its mesh, else
// "node N"), coloured with its first primitive's baseColorFactor; positions carried by the node
// transforms (matrix or TRS) down the tree, metres turned to millimetres and glTF's +Y up turned
// back to +Z up ((x, y, z) → (x, −z, y)). Triangles, strips and fans are read, points and lines
// skipped. The header and chunk lengths are checked against the file before any allocation, and
// every accessor (count, byteOffset, stride, componentType) against its bufferView and the BIN
// chunk before it is read; each node is visited once (a node with two parents or a loop is
// refused). Only the BIN chunk is read (no URI). Throws core::InputError(where, why).
std::vector<core::Part> read_glb(std::string_view bytes, const std::string& where, const ReadLimits& limits);

}  // namespace screwmesh::export_

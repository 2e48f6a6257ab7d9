#pragma once
// Private to screwmesh_export: PLY files (ascii, binary little- and big-endian) read from their bytes.
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The one part of a PLY file (unnamed: the caller names it after the file): the `vertex`
// element's x, y, z (any numeric type, lengths as stored: mm) and the `face` element's
// vertex_indices (or vertex_index) lists, each polygon a fan of triangles (lists of fewer than
// three indices skipped); other elements and properties skipped. The colour is the mean of the
// vertices' red, green, blue (uchar / 255, or float as is), grey without them. Every count of the
// header is checked against the bytes that could hold it before memory is reserved. Throws
// core::InputError(where, why): a malformed header, data shorter than the header says, an index
// out of range ("face 12: vertex index -5 out of range [0, 226)"), a non-finite coordinate or a
// limit reached.
std::vector<core::Part> read_ply(std::string_view bytes, const std::string& where, const ReadLimits& limits);

}  // namespace screwmesh::export_

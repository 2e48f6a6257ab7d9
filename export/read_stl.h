#pragma once
// Private to screwmesh_export: STL files (binary and ASCII) read from their bytes.
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The one part of an STL file (unnamed: the caller names it after the file), three vertices per
// facet as STL stores them (the caller welds), lengths as stored (mm), normals ignored.
// Binary when the size is 84 + 50·count bytes or more (bytes after the facets are ignored) and
// the text does not start with "solid"; ASCII otherwise. Throws core::InputError(where, why) on a
// short binary file, a malformed ASCII facet, a non-finite coordinate or a limit reached.
std::vector<core::Part> read_stl(std::string_view bytes, const std::string& where, const ReadLimits& limits);

}  // namespace screwmesh::export_

#pragma once
// Private to screwmesh_export: Wavefront OBJ files (and the MTL files they name) read from text.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The text of a file beside the OBJ named by its mtllib line, nullopt when there is none (or it
// is over the limits); the reader then leaves the parts grey.
using ReadBeside = std::function<std::optional<std::string>(const std::string& name)>;

// The parts of an OBJ: one per `o` or `g` name (faces before any are one part with an empty
// name, for the caller to name), each holding only the positions its faces use, faces as fans
// of triangles; `f` corners "v", "v/vt", "v//vn", "v/vt/vn", negative indices counted back from
// the last position. Colour: the `Kd` of the material (usemtl, from the mtllib files) in effect
// at the part's first face. Lengths as stored (mm). Throws core::InputError(where, why) naming the
// line: an index 0 or out of range, a malformed number, a non-finite coordinate, a limit reached.
std::vector<core::Part> read_obj(std::string_view text, const std::string& where, const ReadLimits& limits,
                                 const ReadBeside& beside);

}  // namespace screwmesh::export_

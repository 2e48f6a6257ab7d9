#pragma once
// Private to screwmesh_export: 3MF packages read from their bytes, with a cap on what they inflate to.
#include <string>
#include <string_view>
#include <vector>

#include "read_limits.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

// The parts of a 3MF package: one per build item, its object's mesh (and its components', nested
// at most 32 deep) carried by the item's and components' transforms, named after the object
// (else "object ID"), coloured with the object's pid/pindex entry of a basematerials or
// colorgroup resource, lengths in millimetres (the model's unit honoured). The zip is read by
// libzip from memory: an entry whose declared size, or whose bytes as they inflate, pass
// limits.inflated_bytes is refused before (or as soon as) it gets there. The model XML (3MF core:
// resources, objects, vertices, triangles, components, build) is read tag by tag; every index is
// checked against its object's vertices, component references against cycles, and the instanced
// triangle count against the limit before any instance is made. Throws core::InputError(where, why).
std::vector<core::Part> read_3mf(std::string_view bytes, const std::string& where, const ReadLimits& limits);

}  // namespace screwmesh::export_

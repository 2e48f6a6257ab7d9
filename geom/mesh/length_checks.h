#pragma once
// Input checks shared by the tessellations (internal to screwmesh_mesh).
#include <cmath>

#include "screwmesh/core/error.h"

namespace screwmesh::mesh::detail {

// A length that must be finite and > 0 (InputError naming field otherwise).
inline void require_positive_length(double v, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) throw core::InputError(field, "must be a finite length > 0");
}

// A length where 0 means "automatic": finite and ≥ 0.
inline void require_length_or_automatic(double v, const char* field) {
  if (!std::isfinite(v) || v < 0.0) throw core::InputError(field, "must be 0 (automatic) or a finite length > 0");
}

}  // namespace screwmesh::mesh::detail

#pragma once
// Private to screwmesh_export: a position as a file stores it (32-bit float).
//
// Why the barrier: GCC 12.2 at -O2 drops the double→float→double pair when its SLP vectoriser
// packs two such conversions (x and y of a vector), so `double(float(x))` returns x unrounded; a
// facet normal computed from such "stored" corners is then not the normal of the stored facet.
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {

// x rounded to float, as a float that must exist: no folding of the rounding away.
inline float stored_float(double x) {
  float f = float(x);
#if defined(__GNUC__)
  __asm__("" : "+g"(f));
#endif
  return f;
}

// x rounded to float, held in double.
inline double stored_as_float(double x) { return stored_float(x); }

// p · scale rounded to float per coordinate.
inline geom::Vec3 stored_as_float(const geom::Vec3& p, double scale = 1.0) {
  return geom::Vec3(stored_as_float(p.x() * scale), stored_as_float(p.y() * scale), stored_as_float(p.z() * scale));
}

}  // namespace screwmesh::export_

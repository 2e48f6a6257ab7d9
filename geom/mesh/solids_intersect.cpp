#include "screwmesh/mesh/solids_intersect.h"

#include "cgal_queries.h"

namespace screwmesh::mesh {

bool solids_intersect(const core::TriangleMesh& a, const core::TriangleMesh& b) {
  return detail::solids_intersect(a, b);
}

}  // namespace screwmesh::mesh

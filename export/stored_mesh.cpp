#include "stored_mesh.h"

#include <cmath>

#include "float_precision.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {
namespace {

bool finite(const StoredPoint& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

}  // namespace

StoredMesh::StoredMesh(const core::TriangleMesh& mesh, std::string_view part_name)
    : mesh_(mesh), part_name_(part_name) {
  stored_.reserve(mesh.vertices.size());  // not resize: zeroing first cost as much as the rounding
  for (const geom::Vec3& p : mesh.vertices) {
    stored_.push_back({stored_float(p.x()), stored_float(p.y()), stored_float(p.z())});
    all_finite_ = all_finite_ && finite(stored_.back());
  }
}

// The kept triangles of [begin, end), their corners and area normals; refuses an index out of
// range.
void StoredMesh::gather(std::size_t begin, std::size_t end, StoredBatch& b) const {
  const std::size_t n = stored_.size();
  b.size = b.dropped = 0;
  for (std::size_t t = begin; t < end; ++t) {
    const auto& tri = mesh_.triangles[t];
    if (tri[0] >= n || tri[1] >= n || tri[2] >= n) refuse_index(t);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      ++b.dropped;
      continue;
    }
    const std::size_t k = b.size++;
    b.triangle[k] = std::uint32_t(t);
    const StoredPoint &p = stored_[tri[0]], &q = stored_[tri[1]], &r = stored_[tri[2]];
    b.corner[0][k] = &p, b.corner[1][k] = &q, b.corner[2][k] = &r;
    // In double: a sliver keeps the normal of its stored corners where float arithmetic would
    // cancel it to zero or tilt it.
    const double ux = double(q[0]) - p[0], uy = double(q[1]) - p[1], uz = double(q[2]) - p[2];
    const double vx = double(r[0]) - p[0], vy = double(r[1]) - p[1], vz = double(r[2]) - p[2];
    b.nx[k] = uy * vz - uz * vy;
    b.ny[k] = uz * vx - ux * vz;
    b.nz[k] = ux * vy - uy * vx;
  }
}

void StoredMesh::judge(std::size_t begin, std::size_t end, StoredBatch& b) const {
  gather(begin, end, b);
  if (!all_finite_)
    for (std::size_t k = 0; k < b.size; ++k)
      if (!finite(*b.corner[0][k]) || !finite(*b.corner[1][k]) || !finite(*b.corner[2][k]))
        refuse(b.triangle[k], "has a coordinate that is not a finite float");
  std::size_t zero_area = 0;
  for (std::size_t k = 0; k < b.size; ++k)
    zero_area += b.nx[k] * b.nx[k] + b.ny[k] * b.ny[k] + b.nz[k] * b.nz[k] == 0.0;
  if (zero_area == 0) return;
  for (std::size_t k = 0; k < b.size; ++k)
    if (b.nx[k] * b.nx[k] + b.ny[k] * b.ny[k] + b.nz[k] * b.nz[k] == 0.0)
      refuse(b.triangle[k], "is degenerate (zero area in float coordinates)");
}

void StoredMesh::refuse_index(std::size_t t) const {
  const std::size_t n = stored_.size();
  for (std::uint32_t i : mesh_.triangles[t])
    if (i >= n) refuse(t, "has vertex index " + std::to_string(i) + " of " + std::to_string(n));
  refuse(t, "has a vertex index out of range");  // not reached: judge saw one
}

void StoredMesh::refuse(std::size_t t, const std::string& why) const {
  throw core::OutputError("part '" + std::string(part_name_) + "': triangle " + std::to_string(t) + " " + why);
}

}  // namespace screwmesh::export_

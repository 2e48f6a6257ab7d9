// Mass properties of a closed mesh: each triangle (a, b, c) with the reference point o spans a
// signed tetrahedron; its volume det[a−o, b−o, c−o] / 6 and its second moment
// det / 120 · (M K Mᵀ), M = [a−o b−o c−o], K = 1 + I (the canonical tetrahedron's covariance),
// summed, then moved to the centroid (parallel axis) and turned into the inertia tensor
// tr(C) I − C.
#include "screwmesh/mesh/mass_properties.h"

namespace screwmesh::mesh {

MassProperties mass_properties(const core::TriangleMesh& mesh) {
  using geom::Mat3;
  using geom::Vec3;
  MassProperties p;
  if (mesh.vertices.empty()) return p;
  // The vertices' mean as the reference point keeps the sums' digits (a link far from the origin).
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) o += v;
  o /= double(mesh.vertices.size());
  Mat3 k = Mat3::Ones() + Mat3::Identity();
  double volume = 0.0;
  Vec3 first = Vec3::Zero();    // ∫ r dV about o
  Mat3 second = Mat3::Zero();   // ∫ r rᵀ dV about o
  for (const auto& t : mesh.triangles) {
    Mat3 m;
    m.col(0) = mesh.vertices[t[0]] - o;
    m.col(1) = mesh.vertices[t[1]] - o;
    m.col(2) = mesh.vertices[t[2]] - o;
    const double det = m.determinant();
    volume += det / 6.0;
    first += det / 24.0 * (m.col(0) + m.col(1) + m.col(2));
    second += det / 120.0 * (m * k * m.transpose());
  }
  p.volume = volume;
  if (volume == 0.0) return p;
  const Vec3 c = first / volume;
  const Mat3 about_centroid = second - volume * c * c.transpose();
  p.centroid = o + c;
  p.inertia = about_centroid.trace() * Mat3::Identity() - about_centroid;
  return p;
}

}  // namespace screwmesh::mesh

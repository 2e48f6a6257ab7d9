// Bed placement: hull planes, the contact they make, and the motion onto the bed.
#include "screwmesh/mesh/bed_placement.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "screwmesh/mesh/convex_hull.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

// The largest extent of the bounding box (mm), at least 1: the scale of the tolerances.
double size_of(const core::TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return 1.0;
  Vec3 lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return std::max(1.0, (hi - lo).maxCoeff());
}

}  // namespace

std::vector<HullPlane> hull_planes(const core::TriangleMesh& mesh) {
  const core::TriangleMesh hull = convex_hull(mesh);
  const double offset_tol = 1e-7 * size_of(mesh);
  const double cos_tol = std::cos(1e-7);
  std::vector<HullPlane> planes;
  for (const auto& t : hull.triangles) {
    const Vec3 a = hull.vertices[t[0]], b = hull.vertices[t[1]], c = hull.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    const double twice_area = cross.norm();
    if (!(twice_area > 0)) continue;
    const Vec3 n = cross / twice_area;
    const double d = n.dot(a + b + c) / 3.0;
    // Coplanar triangles of one hull face: few planes on a tessellated solid, so a linear search.
    auto same = std::find_if(planes.begin(), planes.end(), [&](const HullPlane& p) {
      return p.normal.dot(n) > cos_tol && std::abs(p.offset - d) < offset_tol;
    });
    if (same == planes.end()) planes.push_back({n, d, 0.0}), same = planes.end() - 1;
    same->hull_area += 0.5 * twice_area;
  }
  // Largest first; equal areas in the order of their normals, so that the choice is the same
  // whatever order the hull's triangles came in.
  std::sort(planes.begin(), planes.end(), [](const HullPlane& p, const HullPlane& q) {
    if (p.hull_area != q.hull_area) return p.hull_area > q.hull_area;
    return std::lexicographical_compare(p.normal.data(), p.normal.data() + 3, q.normal.data(), q.normal.data() + 3);
  });
  return planes;
}

namespace {

// Whether the triangle abc lies in the plane within tol and faces along its normal.
bool lies_in(const HullPlane& plane, const Vec3& a, const Vec3& b, const Vec3& c, double tol) {
  const auto off = [&](const Vec3& p) { return std::abs(plane.normal.dot(p) - plane.offset) > tol; };
  return !off(a) && !off(b) && !off(c) && (b - a).cross(c - a).dot(plane.normal) > 0;
}

}  // namespace

double contact_area(const core::TriangleMesh& mesh, const HullPlane& plane) {
  const double tol = 1e-6 * size_of(mesh);
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    if (lies_in(plane, a, b, c, tol)) area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

std::vector<double> contact_areas(const core::TriangleMesh& mesh, const std::vector<HullPlane>& planes) {
  std::vector<double> area(planes.size(), 0.0);
  const double tol = 1e-6 * size_of(mesh);
  // A triangle lies in a plane only if its normal is the plane's: the planes sorted by the x of
  // their normals, each triangle looks at those within kNormalTol of its own.
  constexpr double kNormalTol = 1e-4;
  std::vector<std::size_t> by_x(planes.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t i, std::size_t j) { return planes[i].normal.x() < planes[j].normal.x(); });
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    const double twice = cross.norm();
    if (!(twice > 0)) continue;
    const Vec3 n = cross / twice;
    auto k = std::lower_bound(by_x.begin(), by_x.end(), n.x() - kNormalTol,
                              [&](std::size_t i, double x) { return planes[i].normal.x() < x; });
    for (; k != by_x.end() && planes[*k].normal.x() <= n.x() + kNormalTol; ++k)
      if ((planes[*k].normal - n).norm() < 2 * kNormalTol && lies_in(planes[*k], a, b, c, tol)) {
        area[*k] += 0.5 * twice;
        break;
      }
  }
  return area;
}

geom::RigidTransform onto_bed(const core::TriangleMesh& mesh, const Vec3& down) {
  geom::RigidTransform m;
  m.rotation = Eigen::Quaterniond::FromTwoVectors(down.normalized(), -Vec3::UnitZ()).toRotationMatrix();
  if (mesh.vertices.empty()) return m;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& v : mesh.vertices) {
    const Vec3 p = m.rotation * v;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  m.translation = {-0.5 * (lo.x() + hi.x()), -0.5 * (lo.y() + hi.y()), -lo.z()};
  return m;
}

geom::RigidTransform lay_flat(const core::TriangleMesh& mesh) {
  const std::vector<HullPlane> planes = hull_planes(mesh);
  if (planes.empty()) return geom::RigidTransform::identity();
  const std::vector<double> contact = contact_areas(mesh, planes);
  // The planes come largest hull area first, so a strict improvement keeps the larger on a tie.
  std::size_t best = 0;
  for (std::size_t i = 1; i < planes.size(); ++i)
    if (contact[i] > contact[best] * (1 + 1e-9)) best = i;
  return onto_bed(mesh, planes[best].normal);
}

}  // namespace screwmesh::mesh

// Bed placement: hull planes, the contact they make, and the motion onto the bed.
#include "screwmesh/mesh/bed_placement.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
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

namespace {

bool lexicographic_less(const Vec3& a, const Vec3& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

// The plane through a hull face from its corners alone (not from how the hull triangulated it,
// which varies from call to call): sorted corners, the normal of the best-spread triple of them
// picked in that order, turned along `outward`; the area of the convex polygon they bound.
HullPlane canonical_plane(std::vector<Vec3> corners, const Vec3& outward) {
  std::sort(corners.begin(), corners.end(), lexicographic_less);
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  const Vec3 p0 = corners.front();
  Vec3 p1 = p0, p2 = p0;
  for (const Vec3& p : corners)
    if ((p - p0).squaredNorm() > (p1 - p0).squaredNorm()) p1 = p;
  const Vec3 e = (p1 - p0).normalized();
  for (const Vec3& p : corners)
    if ((p - p0).cross(e).squaredNorm() > (p2 - p0).cross(e).squaredNorm()) p2 = p;
  Vec3 n = (p1 - p0).cross(p2 - p0).normalized();
  if (n.dot(outward) < 0) n = -n;
  HullPlane plane{n, n.dot(p0), 0.0};
  // The polygon's area: its corners in order of angle about their centroid, in the plane.
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : corners) centre += p;
  centre /= double(corners.size());
  const Vec3 u = e, v = n.cross(e);
  std::vector<std::pair<double, Vec3>> ring;
  for (const Vec3& p : corners) ring.push_back({std::atan2((p - centre).dot(v), (p - centre).dot(u)), p});
  std::sort(ring.begin(), ring.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && lexicographic_less(a.second, b.second));
  });
  for (std::size_t i = 0; i < ring.size(); ++i)
    plane.hull_area += 0.5 * (ring[i].second - centre).cross(ring[(i + 1) % ring.size()].second - centre).dot(n);
  return plane;
}

}  // namespace

std::vector<HullPlane> hull_planes(const core::TriangleMesh& mesh) {
  const core::TriangleMesh hull = convex_hull(mesh);
  const double offset_tol = 1e-7 * size_of(mesh);
  const double cos_tol = std::cos(1e-7);
  // The hull's triangles grouped by plane, visited in order of the x of their normals: a group's
  // first triangle stands for it, and only the groups begun within the normal tolerance of the
  // current x (the last ones begun) can take it.
  struct Facet {
    Vec3 n;
    double d;
    std::array<Vec3, 3> corners;
  };
  std::vector<Facet> facets;
  for (const auto& t : hull.triangles) {
    const Vec3 a = hull.vertices[t[0]], b = hull.vertices[t[1]], c = hull.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    if (!(cross.norm() > 0)) continue;
    const Vec3 n = cross.normalized();
    facets.push_back({n, n.dot(a), {a, b, c}});
  }
  std::sort(facets.begin(), facets.end(), [](const Facet& p, const Facet& q) { return p.n.x() < q.n.x(); });
  const double window = 2e-7;  // |Δn.x| ≤ |Δn| ≤ the angle, 1e-7 rad
  std::vector<HullPlane> first;
  std::vector<std::vector<Vec3>> corners;
  for (const Facet& f : facets) {
    std::size_t g = first.size();
    for (std::size_t k = first.size(); k-- > 0 && first[k].normal.x() >= f.n.x() - window;)
      if (first[k].normal.dot(f.n) > cos_tol && std::abs(first[k].offset - f.d) < offset_tol) {
        g = k;
        break;
      }
    if (g == first.size()) first.push_back({f.n, f.d, 0.0}), corners.emplace_back();
    corners[g].insert(corners[g].end(), f.corners.begin(), f.corners.end());
  }
  std::vector<HullPlane> planes;
  for (std::size_t g = 0; g < first.size(); ++g) planes.push_back(canonical_plane(corners[g], first[g].normal));
  // Largest first; equal areas in the order of their normals, so that the order does not depend
  // on the order the hull's triangles came in.
  std::sort(planes.begin(), planes.end(), [](const HullPlane& p, const HullPlane& q) {
    if (p.hull_area != q.hull_area) return p.hull_area > q.hull_area;
    return lexicographic_less(p.normal, q.normal);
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

namespace {

// The planar faces of mesh: its triangles grouped by plane (normals within 1e-7 rad, offsets
// within 1e-7 of the size), each group with its total area, largest first. The mesh's own
// triangle order decides the grouping, so the same mesh gives the same faces.
std::vector<HullPlane> planar_faces(const core::TriangleMesh& mesh, double size) {
  struct Facet {
    Vec3 n;
    double d, area;
  };
  std::vector<Facet> facets;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    const double twice = cross.norm();
    if (!(twice > 0)) continue;
    const Vec3 n = cross / twice;
    facets.push_back({n, n.dot(a), 0.5 * twice});
  }
  std::stable_sort(facets.begin(), facets.end(), [](const Facet& p, const Facet& q) { return p.n.x() < q.n.x(); });
  const double cos_tol = std::cos(1e-7), offset_tol = 1e-7 * size, window = 2e-7;
  std::vector<HullPlane> faces;
  for (const Facet& f : facets) {
    std::size_t g = faces.size();
    for (std::size_t k = faces.size(); k-- > 0 && faces[k].normal.x() >= f.n.x() - window;)
      if (faces[k].normal.dot(f.n) > cos_tol && std::abs(faces[k].offset - f.d) < offset_tol) {
        g = k;
        break;
      }
    if (g == faces.size()) faces.push_back({f.n, f.d, 0.0});
    faces[g].hull_area += f.area;
  }
  std::stable_sort(faces.begin(), faces.end(), [](const HullPlane& p, const HullPlane& q) { return p.hull_area > q.hull_area; });
  return faces;
}

}  // namespace

geom::RigidTransform lay_flat(const core::TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return geom::RigidTransform::identity();
  // The largest planar face that the whole solid lies behind is the largest contact there is
  // (a plane touches the bed only where faces lie in it): faces by area until one supports the
  // solid, each test O(vertices). A solid with no such face among its kMaxFaces largest falls
  // back to the convex hull's planes.
  constexpr std::size_t kMaxFaces = 4096;
  const double size = size_of(mesh), tol = 1e-6 * size;
  const std::vector<HullPlane> faces = planar_faces(mesh, size);
  for (std::size_t i = 0; i < faces.size() && i < kMaxFaces; ++i) {
    const HullPlane& f = faces[i];
    const bool supports = std::all_of(mesh.vertices.begin(), mesh.vertices.end(),
                                      [&](const Vec3& v) { return f.normal.dot(v) <= f.offset + tol; });
    if (supports) return onto_bed(mesh, f.normal);
  }
  const std::vector<HullPlane> planes = hull_planes(mesh);
  if (planes.empty()) return geom::RigidTransform::identity();
  return onto_bed(mesh, planes.front().normal);
}

}  // namespace screwmesh::mesh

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

bool lexicographic_less(const Vec3& a, const Vec3& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

// One triangle's plane: unit normal n, offset d = n·corner, area; `index` into the triangles.
struct TrianglePlane {
  Vec3 n;
  double d, area;
  std::size_t index;
};

// The planes of the non-degenerate triangles of mesh.
std::vector<TrianglePlane> triangle_planes(const core::TriangleMesh& mesh) {
  std::vector<TrianglePlane> out;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    const double twice = cross.norm();
    if (twice > 0) out.push_back({cross / twice, cross.dot(a) / twice, 0.5 * twice, i});
  }
  return out;
}

// Coplanar triangles grouped (normals within 1e-7 rad, offsets within 1e-7 of `size`): each
// triangle's group, in the order of `planes`, and each group's plane (its first triangle's,
// area 0). Visited in order of the x of the normals, so that only the groups begun within the
// tolerance of the current x, the last ones, can take a triangle; ties keep the given order.
std::vector<std::size_t> group_by_plane(const std::vector<TrianglePlane>& planes, double size,
                                        std::vector<HullPlane>& groups) {
  std::vector<std::size_t> order(planes.size()), group(planes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return planes[i].n.x() < planes[j].n.x(); });
  const double cos_tol = std::cos(1e-7), offset_tol = 1e-7 * size, window = 2e-7;  // |Δn.x| ≤ the angle
  groups.clear();
  for (const std::size_t i : order) {
    const TrianglePlane& f = planes[i];
    std::size_t g = groups.size();
    for (std::size_t k = groups.size(); k-- > 0 && groups[k].normal.x() >= f.n.x() - window;)
      if (groups[k].normal.dot(f.n) > cos_tol && std::abs(groups[k].offset - f.d) < offset_tol) {
        g = k;
        break;
      }
    if (g == groups.size()) groups.push_back({f.n, f.d, 0.0});
    group[i] = g;
  }
  return group;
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
  // The hull's triangles grouped by plane; each plane then made from its group's corners.
  const std::vector<TrianglePlane> facets = triangle_planes(hull);
  std::vector<HullPlane> first;
  const std::vector<std::size_t> group = group_by_plane(facets, size_of(mesh), first);
  std::vector<std::vector<Vec3>> corners(first.size());
  for (std::size_t i = 0; i < facets.size(); ++i)
    for (const std::uint32_t v : hull.triangles[facets[i].index]) corners[group[i]].push_back(hull.vertices[v]);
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
  const std::vector<TrianglePlane> facets = triangle_planes(mesh);
  std::vector<HullPlane> faces;
  const std::vector<std::size_t> group = group_by_plane(facets, size, faces);
  for (std::size_t i = 0; i < facets.size(); ++i) faces[group[i]].hull_area += facets[i].area;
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

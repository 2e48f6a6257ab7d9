// Print orientation: overhang area per hull plane, the least of them.
#include "screwmesh/mesh/print_orientation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/mesh/bed_placement.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

// Each triangle's area-weighted normal (cross product / 2) and the mesh's size, computed once
// for every candidate direction.
struct Facets {
  std::vector<Vec3> area_normal;
  double size = 1.0;
  double total_area = 0.0;
};

Facets facets_of(const core::TriangleMesh& mesh) {
  Facets f;
  f.area_normal.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    f.area_normal.push_back(0.5 * (b - a).cross(c - a));
    f.total_area += f.area_normal.back().norm();
  }
  if (!mesh.vertices.empty()) {
    Vec3 lo = mesh.vertices.front(), hi = lo;
    for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    f.size = std::max(1.0, (hi - lo).maxCoeff());
  }
  return f;
}

double overhang_of(const core::TriangleMesh& mesh, const Facets& f, const Vec3& down, double max_overhang_deg) {
  // The bed is the plane down·x = max over the vertices.
  double bed = -std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) bed = std::max(bed, down.dot(v));
  const double tol = 1e-6 * f.size;
  const double steep = std::sin(max_overhang_deg * core::kRadiansPerDegree);
  double area = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const double a = f.area_normal[i].norm();
    if (!(a > 0) || f.area_normal[i].dot(down) <= steep * a) continue;
    const auto& t = mesh.triangles[i];
    const bool on_bed = down.dot(mesh.vertices[t[0]]) > bed - tol && down.dot(mesh.vertices[t[1]]) > bed - tol &&
                        down.dot(mesh.vertices[t[2]]) > bed - tol;
    if (!on_bed) area += a;
  }
  return area;
}

// The extent of mesh along `down` (mm): its height resting on the plane with that normal.
double height_along(const core::TriangleMesh& mesh, const Vec3& down) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& v : mesh.vertices) lo = std::min(lo, down.dot(v)), hi = std::max(hi, down.dot(v));
  return hi - lo;
}

// A plane the solid touches over less than this (mm²) would start the print on a sliver.
constexpr double kMinContact = 1.0;

}  // namespace

double overhang_area(const core::TriangleMesh& mesh, const Vec3& down, double max_overhang_deg) {
  return overhang_of(mesh, facets_of(mesh), down.normalized(), max_overhang_deg);
}

PrintOrientation print_orientation(const core::TriangleMesh& mesh, int candidates) {
  const std::vector<HullPlane> planes = hull_planes(mesh);
  if (planes.empty()) throw core::InputError("mesh", "spans no volume: no face to print it on");
  const Facets f = facets_of(mesh);
  const double tie = 1e-3 * f.total_area;
  const std::vector<double> contact = contact_areas(mesh, planes);
  PrintOrientation best;
  bool found = false;
  const auto rests = [](const PrintOrientation& o) { return o.contact_area >= kMinContact; };
  // The largest planes, and the planes of largest contact the solid can rest on over an area.
  const std::size_t k = std::size_t(std::max(1, candidates));
  std::vector<char> tried(planes.size(), 0);
  for (std::size_t i = 0; i < planes.size() && i < k; ++i) tried[i] = 1;
  std::vector<std::size_t> by_contact(planes.size());
  for (std::size_t i = 0; i < planes.size(); ++i) by_contact[i] = i;
  std::stable_sort(by_contact.begin(), by_contact.end(), [&](std::size_t a, std::size_t b) { return contact[a] > contact[b]; });
  for (std::size_t j = 0; j < by_contact.size() && j < k && contact[by_contact[j]] >= kMinContact; ++j)
    tried[by_contact[j]] = 1;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (!tried[i]) continue;
    PrintOrientation c;
    c.down = planes[i].normal;
    c.overhang_area = overhang_of(mesh, f, c.down, 45.0);
    c.height = height_along(mesh, c.down);
    c.contact_area = contact[i];
    const double dh = 1e-6 * f.size;
    const bool better =
        !found || (rests(c) && !rests(best)) ||
        (rests(c) == rests(best) &&
         (c.overhang_area < best.overhang_area - tie ||
          (c.overhang_area <= best.overhang_area + tie &&
           (c.height < best.height - dh || (c.height <= best.height + dh && c.contact_area > best.contact_area)))));
    if (better) best = c, found = true;
  }
  best.placement = onto_bed(mesh, best.down);
  return best;
}

}  // namespace screwmesh::mesh

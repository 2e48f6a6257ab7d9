// Print analysis: the parts, their facets classified by what lies below them (CGAL AABB tree
// rays), the least gap between parts (AABB tree distances), the islands (layer_islands.cpp) and
// the verdict. CGAL stays in this translation unit; the header speaks core::TriangleMesh.
#include "screwmesh/mesh/print_analysis.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/mesh/layer_islands.h"
#include "screwmesh/mesh/overhanging_edges.h"

namespace screwmesh::mesh {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TriangleIt>>>;
using Vertex = geom::Vec3;

Point to_point(const Vertex& v) { return {v.x(), v.y(), v.z()}; }

void check_mesh_input(const core::TriangleMesh& mesh, const std::string& name) {
  for (const auto& t : mesh.triangles)
    for (auto v : t) {
      if (v >= mesh.vertices.size())
        throw core::InputError(name, "triangle index " + std::to_string(v) + " out of range");
      if (!mesh.vertices[v].allFinite()) throw core::InputError(name, "a vertex is not finite");
    }
}

void check_options(const PrintAnalysisOptions& o) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!positive(o.layer_height)) throw core::InputError("layer_height", "must be a finite length > 0");
  if (!positive(o.pixel)) throw core::InputError("pixel", "must be a finite length > 0");
  if (!(o.overhang_deg > 0 && o.overhang_deg < 90)) throw core::InputError("overhang_deg", "must be in (0, 90)");
  if (!(std::isfinite(o.fuse_gap) && o.fuse_gap >= 0))
    throw core::InputError("fuse_gap", "must be a finite length ≥ 0");
  if (!(std::isfinite(o.sag_gap) && o.sag_gap >= o.fuse_gap))
    throw core::InputError("sag_gap", "must be finite and ≥ fuse_gap");
}

int find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return int(i);
}

// The triangles of each shell of mesh (triangles sharing a vertex index), in the order of their
// first triangles, with each cavity (negative volume) moved into the smallest positive shell
// whose bounding box contains its own.
std::vector<std::vector<std::uint32_t>> part_triangles(const core::TriangleMesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& t : mesh.triangles) {
    parent[find_root(parent, t[0])] = find_root(parent, t[1]);
    parent[find_root(parent, t[1])] = find_root(parent, t[2]);
  }
  std::vector<int> shell_of_root(mesh.vertices.size(), -1);
  std::vector<std::vector<std::uint32_t>> shells;
  std::vector<double> volume;
  std::vector<Vertex> lo, hi;
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    int& s = shell_of_root[find_root(parent, t[0])];
    if (s < 0) {
      s = int(shells.size());
      shells.emplace_back(), volume.push_back(0);
      lo.push_back(Vertex::Constant(std::numeric_limits<double>::infinity())), hi.push_back(-lo.back());
    }
    shells[s].push_back(f);
    const Vertex &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    volume[s] += a.dot(b.cross(c)) / 6.0;
    lo[s] = lo[s].cwiseMin(a).cwiseMin(b).cwiseMin(c), hi[s] = hi[s].cwiseMax(a).cwiseMax(b).cwiseMax(c);
  }
  std::vector<int> host(shells.size());
  std::iota(host.begin(), host.end(), 0);
  for (std::size_t c = 0; c < shells.size(); ++c) {
    if (!(volume[c] < 0)) continue;
    for (std::size_t s = 0; s < shells.size(); ++s)
      if (volume[s] > 0 && (lo[s].array() <= lo[c].array()).all() && (hi[c].array() <= hi[s].array()).all() &&
          (host[c] == int(c) || volume[s] < volume[host[c]]))
        host[c] = int(s);
  }
  std::vector<std::vector<std::uint32_t>> parts;
  std::vector<int> part_of_shell(shells.size(), -1);
  for (std::size_t s = 0; s < shells.size(); ++s)
    if (host[s] == int(s)) part_of_shell[s] = int(parts.size()), parts.emplace_back();
  for (std::size_t s = 0; s < shells.size(); ++s) {
    auto& p = parts[part_of_shell[host[s]]];
    p.insert(p.end(), shells[s].begin(), shells[s].end());
  }
  for (auto& p : parts) std::sort(p.begin(), p.end());
  return parts;
}

// The triangles `faces` of mesh as a mesh of their own, with only the vertices they use.
core::TriangleMesh submesh(const core::TriangleMesh& mesh, const std::vector<std::uint32_t>& faces) {
  core::TriangleMesh out;
  std::vector<std::uint32_t> index(mesh.vertices.size(), UINT32_MAX);
  for (const std::uint32_t f : faces) {
    std::array<std::uint32_t, 3> t = mesh.triangles[f];
    for (auto& v : t) {
      if (index[v] == UINT32_MAX) {
        index[v] = std::uint32_t(out.vertices.size());
        out.vertices.push_back(mesh.vertices[v]);
      }
      v = index[v];
    }
    out.triangles.push_back(t);
  }
  return out;
}

// Non-degenerate triangles of the parts (a degenerate one stops no ray and breaks CGAL's
// preconditions), with the part each belongs to.
struct Soup {
  std::vector<Triangle> triangles;
  std::vector<int> part;
};

// Those of parts[only] (every part when only < 0), and only those facing up (n_z > 0) when
// facing_up: a ray going down from outside a solid meets it first on such a triangle.
Soup soup_of(const std::vector<core::TriangleMesh>& parts, int only, bool facing_up) {
  Soup s;
  for (int p = 0; p < int(parts.size()); ++p) {
    if (only >= 0 && p != only) continue;
    for (const auto& t : parts[p].triangles) {
      const Vertex &a = parts[p].vertices[t[0]], &b = parts[p].vertices[t[1]], &c = parts[p].vertices[t[2]];
      if (facing_up && !((b - a).cross(c - a).z() > 0)) continue;
      const Triangle tri(to_point(a), to_point(b), to_point(c));
      if (!tri.is_degenerate()) s.triangles.push_back(tri), s.part.push_back(p);
    }
  }
  return s;
}

// The vertical distance from p down to the nearest surface of another part than `own` (soup: the
// triangles facing up); infinite when nothing of another part lies below.
double depth_below(const Tree& tree, const Soup& soup, int own, const Vertex& p) {
  const K::Ray_3 ray(to_point(p), K::Vector_3(0, 0, -1));
  const auto skip = [&](TriangleIt it) { return soup.part[std::size_t(it - soup.triangles.begin())] == own; };
  const auto hit = tree.first_intersection(ray, skip);
  if (!hit) return std::numeric_limits<double>::infinity();
  if (const Point* q = boost::get<Point>(&hit->first)) return p.z() - q->z();
  // A segment when the ray lies in a triangle's plane: never one facing up, but the type has it.
  const auto& s = boost::get<K::Segment_3>(hit->first);
  return p.z() - std::max(s.source().z(), s.target().z());
}

// The sub-triangles per edge of an overhang facet (print_analysis.h): even beyond 1, so that
// the facet's medians are grid lines.
int subdivisions(const Vertex& a, const Vertex& b, const Vertex& c) {
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  int n = static_cast<int>(std::min(double(kMaxSubdivisions), std::ceil(longest / kSampleSpacing)));
  if (n > 1 && n % 2) ++n;
  return std::max(1, n);
}

// Files the area of overhang facet (a, b, c) of part `own` under the classes of what lies below
// each of its sub-triangles (tree: over soup, every part's triangles facing up; null with one part).
void classify_overhang(const Vertex& a, const Vertex& b, const Vertex& c, double area, int own, const Tree* tree,
                       const Soup& soup, const PrintAnalysisOptions& o, PartPrintability& out) {
  if (!tree) {  // no other part: everything is over the bed
    out.overhang_over_bed_mm2 += area;
    return;
  }
  const int n = subdivisions(a, b, c);
  const double weight = area / (double(n) * n);
  const Vertex ab = (b - a) / (3.0 * n), ac = (c - a) / (3.0 * n);
  const auto sample = [&](int u, int v) {  // the centroid at a + u·ab + v·ac
    const double d = depth_below(*tree, soup, own, a + u * ab + v * ac);
    (d < o.fuse_gap ? out.fused_mm2
     : d < o.sag_gap ? out.sag_mm2
     : std::isfinite(d) ? out.overhang_over_part_mm2
                        : out.overhang_over_bed_mm2) += weight;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      sample(3 * i + 1, 3 * j + 1);                   // the sub-triangle pointing like the facet
      if (i + j + 2 <= n) sample(3 * i + 2, 3 * j + 2);  // the one pointing the other way
    }
}

// Whether tree has no point nearer to x than r: a closest-point query whose initial guess, at
// distance r, bounds the search to the boxes within r.
bool nothing_within(const Tree& tree, const Vertex& x, double r) {
  const Point guess(x.x() + r, x.y(), x.z());
  return tree.closest_point(to_point(x), guess) == guess;
}

// The squared distance from the box [lo, hi] to the box b.
double squared_distance(const Vertex& lo, const Vertex& hi, const CGAL::Bbox_3& b) {
  const auto gap = [](double l, double h, double bl, double bh) { return std::max({bl - h, 0.0, l - bh}); };
  const double dx = gap(lo.x(), hi.x(), b.xmin(), b.xmax()), dy = gap(lo.y(), hi.y(), b.ymin(), b.ymax()),
               dz = gap(lo.z(), hi.z(), b.zmin(), b.zmax());
  return dx * dx + dy * dy + dz * dz;
}

// The least distance from a vertex of one part to the triangles of another. Each part's tree is
// queried with the others' vertices, 32 triangles' worth at a time: a block whose bounding
// sphere has nothing within the least distance so far is passed over whole; in a block that is
// not, each vertex's query starts from the last closest point or, when that is farther, from a
// point at the least distance so far (which bounds the search to the boxes around the vertex).
double least_gap(const std::vector<core::TriangleMesh>& parts) {
  constexpr std::size_t kBlock = 32;
  double best2 = std::numeric_limits<double>::infinity();
  if (parts.size() < 2) return best2;
  for (int j = 0; j < int(parts.size()); ++j) {
    const Soup soup = soup_of(parts, j, false);
    if (soup.triangles.empty()) continue;
    Tree tree(soup.triangles.begin(), soup.triangles.end());
    tree.do_not_accelerate_distance_queries();
    Point last = soup.triangles.front().vertex(0);
    for (int i = 0; i < int(parts.size()); ++i) {
      if (i == j) continue;
      const core::TriangleMesh& m = parts[i];
      for (std::size_t first = 0; first < m.triangles.size(); first += kBlock) {
        const std::size_t end = std::min(m.triangles.size(), first + kBlock);
        Vertex lo = Vertex::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (std::size_t f = first; f < end; ++f)
          for (auto v : m.triangles[f]) lo = lo.cwiseMin(m.vertices[v]), hi = hi.cwiseMax(m.vertices[v]);
        if (squared_distance(lo, hi, tree.bbox()) >= best2) continue;
        if (std::isfinite(best2) && nothing_within(tree, (lo + hi) / 2, std::sqrt(best2) + (hi - lo).norm() / 2))
          continue;
        for (std::size_t f = first; f < end; ++f)
          for (auto v : m.triangles[f]) {
            const Vertex& x = m.vertices[v];
            const Point p = to_point(x);
            // The guess: the last closest point, or a point at the least distance when that is nearer.
            const Point guess =
                CGAL::squared_distance(p, last) <= best2 ? last : Point(x.x() + std::sqrt(best2), x.y(), x.z());
            const Point q = tree.closest_point(p, guess);
            if (q == guess && guess != last) continue;  // nothing nearer than the least distance
            last = q;
            best2 = std::min(best2, CGAL::squared_distance(p, q));
          }
      }
    }
  }
  return std::sqrt(best2);
}

PrintVerdict verdict_of(const std::vector<PartPrintability>& parts) {
  PrintVerdict v = PrintVerdict::free;
  for (const auto& p : parts) {
    if (p.fused_mm2 + p.sag_mm2 > kAreaThreshold) return PrintVerdict::fused;
    if (p.overhang_over_bed_mm2 + p.overhang_over_part_mm2 > kAreaThreshold || p.floating_islands > 0 ||
        p.overhanging_edges_mm > kEdgeThreshold)
      v = PrintVerdict::needs_support;
  }
  return v;
}

PrintAnalysis analyze(const std::vector<core::TriangleMesh>& parts, const PrintAnalysisOptions& o) {
  PrintAnalysis out;
  out.parts.resize(parts.size());
  double bed = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& t : parts[p].triangles)
      for (auto v : t) lo = std::min(lo, parts[p].vertices[v].z()), hi = std::max(hi, parts[p].vertices[v].z());
    if (parts[p].triangles.empty()) continue;
    out.parts[p].lowest_z = lo, out.parts[p].height = hi - lo;
    bed = std::min(bed, lo);
  }
  if (!std::isfinite(bed)) return out;
  // One tree of every part's triangles facing up, for the rays; none when there is no other part.
  const Soup soup = parts.size() > 1 ? soup_of(parts, -1, true) : Soup{};
  std::optional<Tree> tree;
  if (!soup.triangles.empty()) tree.emplace(soup.triangles.begin(), soup.triangles.end());
  const double steep = std::sin(o.overhang_deg * core::kRadiansPerDegree) + 1e-6;
  for (int p = 0; p < int(parts.size()); ++p) {
    PartPrintability& r = out.parts[p];
    for (const auto& t : parts[p].triangles) {
      const Vertex &a = parts[p].vertices[t[0]], &b = parts[p].vertices[t[1]], &c = parts[p].vertices[t[2]];
      const Vertex cross = (b - a).cross(c - a);
      const double twice_area = cross.norm();
      if (!(twice_area > 0)) continue;
      const double nz = cross.z() / twice_area;
      const bool on_bed =
          a.z() - bed <= kBedTolerance && b.z() - bed <= kBedTolerance && c.z() - bed <= kBedTolerance;
      if (on_bed && nz < -0.999)
        r.bed_contact_mm2 += twice_area / 2;
      else if (nz < -steep)
        classify_overhang(a, b, c, twice_area / 2, p, tree ? &*tree : nullptr, soup, o, r);
    }
    const LayerIslands islands = layer_islands(parts[p], bed, o.layer_height, o.pixel);
    r.floating_islands = islands.count;
    r.lowest_island_z = islands.lowest_z;
    r.overhanging_edges_mm = overhanging_edge_length(parts[p], bed, o.overhang_deg);
  }
  out.min_gap_mm = least_gap(parts);
  out.verdict = verdict_of(out.parts);
  return out;
}

}  // namespace

PrintAnalysis analyze_print(const core::TriangleMesh& mesh, const PrintAnalysisOptions& options) {
  check_mesh_input(mesh, "mesh");
  check_options(options);
  std::vector<core::TriangleMesh> parts;
  for (const auto& faces : part_triangles(mesh)) parts.push_back(submesh(mesh, faces));
  return analyze(parts, options);
}

PrintAnalysis analyze_print(const std::vector<core::TriangleMesh>& parts, const PrintAnalysisOptions& options) {
  for (std::size_t k = 0; k < parts.size(); ++k) check_mesh_input(parts[k], core::element("parts", k));
  check_options(options);
  return analyze(parts, options);
}

std::string_view verdict_name(PrintVerdict verdict) {
  switch (verdict) {
    case PrintVerdict::free: return "free";
    case PrintVerdict::needs_support: return "needs support";
    case PrintVerdict::fused: return "fused";
  }
  return "free";
}

}  // namespace screwmesh::mesh

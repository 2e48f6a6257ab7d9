// Mesh validity: the combinatorics (edges, fans, components, genus, volume) here without CGAL;
// the exact geometric predicates in cgal_queries.cpp.
#include "screwmesh/mesh/mesh_validity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "cgal_queries.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

struct DisjointSets {
  std::vector<std::uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

bool repeats_index(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

// One side of a triangle: undirected key (lo, hi), the triangle, the corner it starts at, and
// whether it runs lo → hi.
struct HalfEdge {
  std::uint64_t key;
  std::uint32_t face;
  std::uint8_t corner;
  bool forward;
};

std::uint8_t corner_of(const Triangle& t, std::uint32_t v) {
  return static_cast<std::uint8_t>(t[0] == v ? 0 : t[1] == v ? 1 : 2);
}

// Edge classification and the fans around each vertex: corners (3 f + i) of triangles that share
// a manifold edge are joined; a vertex whose corners fall into more than one set has several fans.
void check_edges_and_fans(const core::TriangleMesh& mesh, MeshValidity& r) {
  const auto& tris = mesh.triangles;
  std::vector<HalfEdge> edges;
  edges.reserve(3 * tris.size());
  for (std::uint32_t f = 0; f < tris.size(); ++f) {
    if (repeats_index(tris[f])) continue;
    for (std::uint8_t i = 0; i < 3; ++i) {
      const std::uint32_t a = tris[f][i], b = tris[f][(i + 1) % 3];
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      edges.push_back({lo << 32 | hi, f, i, a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });

  DisjointSets corners(3 * tris.size());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const std::size_t n = j - i;
    if (n == 1) ++r.boundary_edges;
    if (n >= 3) ++r.non_manifold_edges;
    if (n == 2) {
      const HalfEdge& e = edges[i];
      const HalfEdge& g = edges[i + 1];
      if (e.forward == g.forward) ++r.misoriented_edges;
      const std::uint32_t a = static_cast<std::uint32_t>(e.key >> 32);
      const std::uint32_t b = static_cast<std::uint32_t>(e.key & 0xffffffffu);
      for (std::uint32_t v : {a, b})
        corners.unite(3 * e.face + corner_of(tris[e.face], v), 3 * g.face + corner_of(tris[g.face], v));
    }
    i = j;
  }

  std::vector<std::uint64_t> vertex_fan;  // (vertex << 32) | fan root
  vertex_fan.reserve(3 * tris.size());
  for (std::uint32_t f = 0; f < tris.size(); ++f) {
    if (repeats_index(tris[f])) continue;
    for (std::uint32_t i = 0; i < 3; ++i)
      vertex_fan.push_back(std::uint64_t{tris[f][i]} << 32 | corners.find(3 * f + i));
  }
  std::sort(vertex_fan.begin(), vertex_fan.end());
  vertex_fan.erase(std::unique(vertex_fan.begin(), vertex_fan.end()), vertex_fan.end());
  for (std::size_t i = 0; i < vertex_fan.size();) {
    std::size_t j = i;
    while (j < vertex_fan.size() && vertex_fan[j] >> 32 == vertex_fan[i] >> 32) ++j;
    if (j - i > 1) ++r.non_manifold_vertices;
    i = j;
  }
}

// Components (triangles sharing a vertex) and, for a closed manifold, the genus from the Euler
// characteristic of each component: χ = V − E + F = 2 − 2g with E = 3F/2.
void count_components_and_genus(const core::TriangleMesh& mesh, MeshValidity& r) {
  const std::size_t nv = mesh.vertices.size();
  DisjointSets sets(nv);
  std::vector<char> used(nv, 0);
  for (const auto& t : mesh.triangles) {
    for (auto v : t) used[v] = 1;
    sets.unite(t[0], t[1]);
    sets.unite(t[1], t[2]);
  }
  std::vector<long long> faces(nv, 0), verts(nv, 0);
  for (const auto& t : mesh.triangles) ++faces[sets.find(t[0])];
  for (std::uint32_t v = 0; v < nv; ++v)
    if (used[v]) {
      ++r.vertices;
      ++verts[sets.find(v)];
    }
  long long genus = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!used[v] || sets.find(v) != v) continue;
    ++r.components;
    const long long chi = verts[v] - 3 * faces[v] / 2 + faces[v];
    genus += (2 - chi) / 2;
  }
  if (r.closed && r.manifold) r.genus = static_cast<int>(genus);
}

// Signed volume by the divergence theorem, about the first vertex to limit cancellation.
double signed_volume(const core::TriangleMesh& mesh, std::vector<double>* per_component,
                     const std::vector<std::uint32_t>& component_of_face) {
  if (mesh.triangles.empty()) return 0.0;
  const geom::Vec3 o = mesh.vertices[mesh.triangles[0][0]];
  double total = 0.0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const double v = (mesh.vertices[t[0]] - o).dot((mesh.vertices[t[1]] - o).cross(mesh.vertices[t[2]] - o)) / 6.0;
    total += v;
    if (per_component) (*per_component)[component_of_face[f]] += v;
  }
  return total;
}

// Without exact self-intersection freedom does_bound_a_volume is undefined; then each connected
// component must enclose positive volume on its own.
bool every_component_positive(const core::TriangleMesh& mesh) {
  DisjointSets sets(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    sets.unite(t[0], t[1]);
    sets.unite(t[1], t[2]);
  }
  std::vector<std::uint32_t> comp(mesh.triangles.size());
  for (std::size_t f = 0; f < comp.size(); ++f) comp[f] = sets.find(mesh.triangles[f][0]);
  std::vector<double> vol(mesh.vertices.size(), 0.0);
  signed_volume(mesh, &vol, comp);
  for (std::size_t f = 0; f < comp.size(); ++f)
    if (!(vol[comp[f]] > 0.0)) return false;
  return true;
}

}  // namespace

MeshValidity check_mesh(const core::TriangleMesh& mesh) {
  MeshValidity r;
  r.triangles = mesh.triangles.size();
  for (const auto& t : mesh.triangles)
    if (t[0] >= mesh.vertices.size() || t[1] >= mesh.vertices.size() || t[2] >= mesh.vertices.size())
      ++r.bad_indices;
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) ++r.non_finite_vertices;
  if (r.bad_indices > 0 || r.non_finite_vertices > 0 || mesh.triangles.empty()) return r;

  r.degenerate_faces = detail::count_collinear_faces(mesh);  // a repeated vertex is collinear too
  check_edges_and_fans(mesh, r);
  r.closed = r.boundary_edges == 0;
  r.manifold = r.non_manifold_edges == 0 && r.non_manifold_vertices == 0;
  r.oriented = r.manifold && r.misoriented_edges == 0;
  count_components_and_genus(mesh, r);
  r.volume = signed_volume(mesh, nullptr, {});

  const bool combinatorial_manifold = r.oriented && r.degenerate_faces == 0;
  r.self_intersecting = detail::self_intersects(mesh, combinatorial_manifold);
  if (r.closed && combinatorial_manifold)
    r.outward = r.self_intersecting ? every_component_positive(mesh) : detail::bounds_a_volume(mesh);
  r.valid = r.closed && r.manifold && r.outward && !r.self_intersecting && r.volume > 0.0 &&
            r.degenerate_faces == 0;
  return r;
}

}  // namespace screwmesh::mesh

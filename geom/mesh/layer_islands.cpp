// Layer islands: each slice of a part rasterised as runs of cells, its 4-connected regions, and
// whether each overlaps the slice below. Runs, not cells: a slice costs what its outline crosses,
// not its area, which keeps a 60 mm tall part at 0.1 mm cells in milliseconds.
#include "screwmesh/mesh/layer_islands.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "screwmesh/core/error.h"

namespace screwmesh::mesh {
namespace {

using Vertex = Eigen::Vector3d;

// The cells [lo, hi) of one raster row.
struct Run {
  int lo = 0, hi = 0;
};

// A slice's cells as runs, row by row: row r's runs are runs[row_start[r] .. row_start[r + 1]),
// in increasing columns, never touching each other.
struct SliceRaster {
  std::vector<Run> runs;
  std::vector<int> row_start;
};

// The part's raster: cell (column i, row r) has its centre at (x0 + (i + ½) cell, y0 + (r + ½) cell).
struct Grid {
  double x0 = 0, y0 = 0, cell = 1;
  int cols = 1, rows = 1;
  // The first index whose centre is at or beyond coordinate u (of origin u0): centres in [a, b)
  // are the indices [first(a), first(b)), so runs that share an end never share a cell.
  int first(double u, double u0, int count) const {
    const double i = std::ceil((u - u0) / cell - 0.5);
    return static_cast<int>(std::clamp(i, 0.0, double(count)));
  }
};

Grid grid_over(const core::TriangleMesh& part, double pixel) {
  Vertex lo = Vertex::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& t : part.triangles)
    for (auto v : t) lo = lo.cwiseMin(part.vertices[v]), hi = hi.cwiseMax(part.vertices[v]);
  Grid g;
  g.x0 = lo.x(), g.y0 = lo.y();
  g.cell = std::max(pixel, std::max(hi.x() - lo.x(), hi.y() - lo.y()) / kMaxRasterCells);
  g.cols = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / g.cell)));
  g.rows = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / g.cell)));
  return g;
}

// Where edge (i, j) crosses the plane z, computed from its lower-indexed end so that the two
// triangles of the edge get the same bits and the outline closes exactly.
Eigen::Vector2d edge_crossing(const core::TriangleMesh& part, std::uint32_t i, std::uint32_t j, double z) {
  if (i > j) std::swap(i, j);
  const Vertex &a = part.vertices[i], &b = part.vertices[j];
  const double s = (z - a.z()) / (b.z() - a.z());
  return {a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y())};
}

// The slice z of the triangles in `active` as runs. A vertex at z counts as above it, so every
// crossing edge has one end strictly below; the segments' crossings with each row centre, paired
// by the even-odd rule, give the runs.
SliceRaster rasterise(const core::TriangleMesh& part, const std::vector<std::uint32_t>& active, double z,
                      const Grid& g, std::vector<std::pair<int, double>>& crossings) {
  crossings.clear();
  for (const std::uint32_t f : active) {
    const auto& t = part.triangles[f];
    Eigen::Vector2d ends[2];
    int found = 0;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t i = t[e], j = t[(e + 1) % 3];
      if ((part.vertices[i].z() >= z) != (part.vertices[j].z() >= z) && found < 2)
        ends[found++] = edge_crossing(part, i, j, z);
    }
    if (found < 2 || ends[0].y() == ends[1].y()) continue;
    const Eigen::Vector2d& a = ends[0].y() < ends[1].y() ? ends[0] : ends[1];
    const Eigen::Vector2d& b = ends[0].y() < ends[1].y() ? ends[1] : ends[0];
    const double slope = (b.x() - a.x()) / (b.y() - a.y());
    for (int r = g.first(a.y(), g.y0, g.rows), end = g.first(b.y(), g.y0, g.rows); r < end; ++r)
      crossings.emplace_back(r, a.x() + (g.y0 + (r + 0.5) * g.cell - a.y()) * slope);
  }
  std::sort(crossings.begin(), crossings.end());
  SliceRaster s;
  s.row_start.assign(g.rows + 1, 0);
  for (std::size_t k = 0; k < crossings.size();) {
    const int r = crossings[k].first;
    std::size_t end = k;
    while (end < crossings.size() && crossings[end].first == r) ++end;
    for (; k + 1 < end; k += 2) {  // an odd crossing left (an open mesh) is dropped
      Run run{g.first(crossings[k].second, g.x0, g.cols), g.first(crossings[k + 1].second, g.x0, g.cols)};
      if (run.lo >= run.hi) continue;
      if (s.row_start[r + 1] > 0 && s.runs.back().hi >= run.lo)
        s.runs.back().hi = std::max(s.runs.back().hi, run.hi);
      else
        s.runs.push_back(run), ++s.row_start[r + 1];
    }
    k = end;
  }
  std::partial_sum(s.row_start.begin(), s.row_start.end(), s.row_start.begin());
  return s;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Calls f(j) for each run j of s's row q within d columns of `run` (cell centres at most d
// cells apart along the row: d = 1 is touching, at a side or a corner).
template <class F>
void for_each_near(const SliceRaster& s, int q, const Run& run, int d, F f) {
  const auto first = s.runs.begin() + s.row_start[q], last = s.runs.begin() + s.row_start[q + 1];
  // Runs of a row are ordered by both ends: skip those ending more than d columns left of run.
  auto it = std::lower_bound(first, last, run.lo, [d](const Run& b, int lo) { return b.hi - 1 + d < lo; });
  for (; it != last && it->lo <= run.hi - 1 + d; ++it) f(int(it - s.runs.begin()));
}

// The regions of s: each run's root in a union-find over runs, cells at most two apart (a side,
// a corner, or one empty cell between: 0.2 mm at the default cell, under an extrusion's width)
// joined. Not 4-connected: the thin sliver where a slanted surface starts is one island, where
// 4-connectivity would count its cells that touch at corners, and the cells of it that
// sampling leaves one apart, as islands of their own.
std::vector<int> regions(const SliceRaster& s, int rows) {
  std::vector<int> parent(s.runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto join = [&](int a, int b) { parent[find_root(parent, a)] = find_root(parent, b); };
  for (int r = 0; r < rows; ++r)
    for (int i = s.row_start[r]; i < s.row_start[r + 1]; ++i) {
      if (i > s.row_start[r] && s.runs[i].lo - s.runs[i - 1].hi <= 1) join(i - 1, i);
      for (int q = std::max(0, r - 2); q < r; ++q) for_each_near(s, q, s.runs[i], 2, [&](int j) { join(j, i); });
    }
  for (std::size_t i = 0; i < parent.size(); ++i) find_root(parent, int(i));
  return parent;
}

// Whether `run` of row r overlaps below's cells dilated by one cell (their 8 neighbours).
bool rests_on(const Run& run, int r, const SliceRaster& below, int rows) {
  if (below.runs.empty()) return false;  // nothing below (its rows were never laid out)
  bool found = false;
  for (int q = std::max(0, r - 1); q <= std::min(rows - 1, r + 1) && !found; ++q)
    for_each_near(below, q, run, 1, [&](int) { found = true; });
  return found;
}

}  // namespace

LayerIslands layer_islands(const core::TriangleMesh& part, double bed_z, double layer_height, double pixel) {
  if (!(std::isfinite(layer_height) && layer_height > 0))
    throw core::InputError("layer_height", "must be a finite length > 0");
  if (!(std::isfinite(pixel) && pixel > 0)) throw core::InputError("pixel", "must be a finite length > 0");
  LayerIslands out;
  if (part.triangles.empty()) return out;
  const Grid g = grid_over(part, pixel);
  std::vector<double> zmin(part.triangles.size()), zmax(part.triangles.size());
  std::vector<std::uint32_t> order(part.triangles.size());
  for (std::size_t f = 0; f < order.size(); ++f) {
    const auto& t = part.triangles[f];
    zmin[f] = std::min({part.vertices[t[0]].z(), part.vertices[t[1]].z(), part.vertices[t[2]].z()});
    zmax[f] = std::max({part.vertices[t[0]].z(), part.vertices[t[1]].z(), part.vertices[t[2]].z()});
    order[f] = std::uint32_t(f);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return zmin[a] < zmin[b]; });
  const double top = *std::max_element(zmax.begin(), zmax.end());
  const double bottom = zmin[order.front()];
  const double h = std::max(layer_height, (top - bottom) / kMaxSlices);
  // The first slice that can cross the part: k with bed_z + (k + ½) h ≥ bottom.
  long k = std::max(0L, static_cast<long>(std::ceil((bottom - bed_z) / h - 0.5)));
  std::vector<std::uint32_t> active;
  std::vector<std::pair<int, double>> crossings;
  SliceRaster below;
  std::size_t next = 0;
  for (;; ++k) {
    const double z = bed_z + (static_cast<double>(k) + 0.5) * h;
    if (z >= top) break;
    // Triangles with a vertex strictly below z and one at or above it.
    while (next < order.size() && zmin[order[next]] < z) active.push_back(order[next++]);
    std::erase_if(active, [&](std::uint32_t f) { return zmax[f] < z; });
    SliceRaster slice = rasterise(part, active, z, g, crossings);
    if (k > 0 && !slice.runs.empty()) {
      const std::vector<int> root = regions(slice, g.rows);
      std::vector<char> rests(slice.runs.size(), 0);
      for (int r = 0; r < g.rows; ++r)
        for (int i = slice.row_start[r]; i < slice.row_start[r + 1]; ++i)
          if (!rests[root[i]] && rests_on(slice.runs[i], r, below, g.rows)) rests[root[i]] = 1;
      for (std::size_t i = 0; i < root.size(); ++i)
        if (root[i] == int(i) && !rests[i]) {
          if (out.count++ == 0) out.lowest_z = bed_z + static_cast<double>(k) * h;
        }
    }
    below = std::move(slice);
  }
  return out;
}

}  // namespace screwmesh::mesh

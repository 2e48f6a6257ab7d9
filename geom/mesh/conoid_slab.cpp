#include "screwmesh/mesh/conoid_slab.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_set>

#include "screwmesh/core/error.h"
#include "screwmesh/mesh/ruled_surface_sampling.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;
constexpr double pi = std::numbers::pi;

// Coordinates about the nodal line: Z along it, origin at its point().
struct AxisFrame {
  geom::Mat3 r;  // rows e1, e2, ez: world → local
  Vec3 origin;
  explicit AxisFrame(const geom::Line& nodal) : origin(nodal.point()) {
    const Vec3 ez = nodal.direction.normalized(), e1 = geom::any_perpendicular(ez);
    r.row(0) = e1;
    r.row(1) = ez.cross(e1);
    r.row(2) = ez;
  }
  Vec3 local(const Vec3& x) const { return r * (x - origin); }
  Vec3 world(const Vec3& x) const { return r.transpose() * x + origin; }
};

// A generator seen from the nodal line: its turn φ, its height z where it meets the line, the t at
// which it does, and ∂z/∂φ.
struct Generator {
  double phi, z, t_axis, slope = 0.0;
};

// The generators of s at the samples us, in increasing φ. A right conoid's generators are
// perpendicular intersectors of its nodal line (for the finite screw cylindroid, Ramahi-Tokad
// eqs. (19)-(20), meeting it at Y_α of eq. (21); for the cylindroid of two screws, z = A sin 2θ in
// the principal frame, Perez Gracia eq. (3.11)): refused with InputError ("nodal_line") otherwise,
// and ("u") unless they turn monotonically through at most a half turn, so that off the nodal line
// the surface is a graph over its plane. ∂z/∂φ by central differences (one-sided at the ends).
std::vector<Generator> generators_about(const RuledSurface& s, const std::vector<double>& us,
                                        const AxisFrame& frame) {
  std::vector<Generator> g;
  const double scale = std::max({1.0, std::abs(s.t0), std::abs(s.t1)});
  for (const double u : us) {
    const Vec3 f = frame.local(s.foot(u)), d = frame.r * s.direction(u);
    if (std::abs(d.z()) > 1e-9) throw core::InputError("nodal_line", "a generator is not perpendicular to it");
    const double t_axis = -(f.x() * d.x() + f.y() * d.y()) / (d.x() * d.x() + d.y() * d.y());
    if (std::hypot(f.x() + t_axis * d.x(), f.y() + t_axis * d.y()) > 1e-7 * (scale + f.norm()))
      throw core::InputError("nodal_line", "a generator does not meet it");
    double phi = std::atan2(d.y(), d.x());
    if (!g.empty()) phi = g.back().phi + std::remainder(phi - g.back().phi, 2.0 * pi);
    g.push_back({phi, f.z(), t_axis});
  }
  const std::size_t n = g.size();
  const double sense = g.back().phi > g.front().phi ? 1.0 : -1.0;
  for (std::size_t i = 1; i < n; ++i)
    if (!(sense * (g[i].phi - g[i - 1].phi) > 0.0))
      throw core::InputError("u", "the generators must turn monotonically about the nodal line");
  if (std::abs(g.back().phi - g.front().phi) > pi + 1e-9)
    throw core::InputError("u", "the generators turn through more than a half turn: the surface covers itself");
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    g[i].slope = (g[b].z - g[a].z) / (g[b].phi - g[a].phi);
  }
  if (sense < 0) std::reverse(g.begin(), g.end());  // columns in increasing φ
  return g;
}

// A ray of the planar triangulation: a generator (or, for t < 0, its half beyond the nodal line at
// φ + π) with the distances ρ of its samples.
struct Column {
  double phi, z, slope;
  std::vector<double> rho;
};

std::vector<double> radii(double lo, double hi, double step) {
  const auto k = static_cast<std::size_t>(std::max(1.0, std::ceil((hi - lo) / step)));
  std::vector<double> r(k + 1);
  for (std::size_t j = 0; j <= k; ++j) r[j] = j == k ? hi : lo + (hi - lo) * static_cast<double>(j) / static_cast<double>(k);
  return r;
}

// The planar triangulation (counter-clockwise seen from +Z) of consecutive columns, each strip a
// zipper between two rays: every triangle has an edge on one ray and its apex on the other, so it
// is positively oriented whenever the rays are less than π apart and ρ > 0.
struct Domain {
  std::vector<std::array<std::uint32_t, 2>> points;  // (column, sample)
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

void zipper(const std::vector<double>& p, std::uint32_t pbase, const std::vector<double>& q,
            std::uint32_t qbase, Domain& dom) {
  std::size_t i = 0, j = 0;
  while (i + 1 < p.size() || j + 1 < q.size()) {
    const bool along_p = j + 1 == q.size() || (i + 1 < p.size() && p[i + 1] <= q[j + 1]);
    const auto pi_ = static_cast<std::uint32_t>(pbase + i), qj = static_cast<std::uint32_t>(qbase + j);
    if (along_p) {
      dom.triangles.push_back({pi_, pi_ + 1, qj});
      ++i;
    } else {
      dom.triangles.push_back({pi_, qj + 1, qj});
      ++j;
    }
  }
}

// Appends the columns of one sector (increasing φ; closed: a full turn) and its strips.
void add_sector(const std::vector<Column>& sector, bool closed, std::vector<Column>& cols, Domain& dom) {
  std::vector<std::uint32_t> base;
  for (const Column& c : sector) {
    base.push_back(static_cast<std::uint32_t>(dom.points.size()));
    for (std::size_t k = 0; k < c.rho.size(); ++k)
      dom.points.push_back({static_cast<std::uint32_t>(cols.size()), static_cast<std::uint32_t>(k)});
    cols.push_back(c);
  }
  const std::size_t n = sector.size();
  for (std::size_t c = 0; c + 1 < n; ++c) zipper(sector[c].rho, base[c], sector[c + 1].rho, base[c + 1], dom);
  if (closed) zipper(sector[n - 1].rho, base[n - 1], sector[0].rho, base[0], dom);
}

// The vertical half-thickness (mm) that gives normal half-thickness `half` on the graph
// z = f(ρ, φ) at distance ρ from the nodal line, for a generator of slope ∂z/∂φ: to first order
// half √(1 + (∂z/∂φ)²/ρ²), frozen at hub_radius inside it (the hub hides it there).
struct HalfHeight {
  double half, hub_radius;
  double operator()(double slope, double rho) const {
    const double r = std::max(rho, hub_radius);
    return half * std::sqrt(1.0 + slope * slope / (r * r));
  }
};

// The columns of the two sides of the generators (side 0: t > t_axis, ray φ; side 1: t < t_axis,
// ray φ + π), each sampled every `step` from inner_radius (or the nearer end of the t range) to
// its far end; needs_hub: some generator's range reaches inside inner_radius.
struct Sides {
  std::vector<Column> side[2];
  bool needs_hub = false;
};

Sides split_generators(const RuledSurface& s, const std::vector<Generator>& gens, double inner_radius,
                       double step) {
  Sides out;
  std::size_t absent[2] = {0, 0};
  for (const Generator& g : gens) {
    const double lo[2] = {s.t0 - g.t_axis, g.t_axis - s.t1}, hi[2] = {s.t1 - g.t_axis, g.t_axis - s.t0};
    for (int k = 0; k < 2; ++k) {
      const double start = std::max(lo[k], 0.0);
      if (hi[k] > 0.0 && start < inner_radius) out.needs_hub = true;
      const double from = std::max(start, inner_radius);
      if (!(hi[k] > from)) {
        ++absent[k];
        continue;
      }
      out.side[k].push_back({g.phi + k * pi, g.z, g.slope, radii(from, hi[k], step)});
    }
  }
  // A side present on some generators only would leave a domain with holes in it.
  for (int k = 0; k < 2; ++k)
    if (absent[k] != 0 && absent[k] != gens.size())
      throw core::InputError("t", "the range must reach beyond the hub on every generator or on none");
  return out;
}

// The heights along the nodal line that a hub must enclose: the slab's inner walls, at
// inner_radius, of every generator.
void set_hub_heights(const std::vector<Generator>& gens, const HalfHeight& half_height, double inner_radius,
                     ConoidSlab& out) {
  out.hub_z_min = std::numeric_limits<double>::infinity();
  out.hub_z_max = -out.hub_z_min;
  for (const Generator& g : gens) {
    const double h = half_height(g.slope, inner_radius);
    out.hub_z_min = std::min(out.hub_z_min, g.z - h);
    out.hub_z_max = std::max(out.hub_z_max, g.z + h);
  }
}

// The union of two columns on one ray: both sets of samples, sorted, without repeats.
Column merged(Column a, const Column& b) {
  a.rho.insert(a.rho.end(), b.rho.begin(), b.rho.end());
  std::sort(a.rho.begin(), a.rho.end());
  a.rho.erase(std::unique(a.rho.begin(), a.rho.end()), a.rho.end());
  return a;
}

// The planar triangulation of both sides. Sides whose facing generators are within the chordal
// error of each other at the rim are one annulus (a half turn, or a range such as Ramahi-Tokad's
// |α| ≤ π − 0.001); the rays where they meet carry the samples of both, on the first side's ray.
// Otherwise each side of at least two columns is a sector of its own.
void triangulate_sides(const Sides& sides, double chordal_error, double inner_radius, std::vector<Column>& cols,
                       Domain& dom) {
  const auto& side = sides.side;
  const bool both = !side[0].empty() && !side[1].empty();
  const double gap = both ? side[1].front().phi - side[0].back().phi : 1.0;
  double rim = inner_radius;
  for (const auto& one : side)
    for (const Column& c : one) rim = std::max(rim, c.rho.back());
  if (both && gap <= chordal_error / rim) {
    std::vector<Column> ring(side[0].begin(), side[0].end() - 1);
    ring.push_back(merged(side[0].back(), side[1].front()));
    ring.insert(ring.end(), side[1].begin() + 1, side[1].end() - 1);
    ring.front() = merged(ring.front(), side[1].back());
    add_sector(ring, true, cols, dom);
  } else {
    for (int k = 0; k < 2; ++k)
      if (side[k].size() >= 2) add_sector(side[k], false, cols, dom);
  }
}

// The closed slab over the domain: a top (vertex 2i) and a bottom (2i + 1) copy of every domain
// point, half_height above and below the surface along the nodal line, and walls standing on the
// domain's boundary (its edges without their reverse; the domain on their left).
core::TriangleMesh thickened(const Domain& dom, const std::vector<Column>& cols, const HalfHeight& half_height,
                             const AxisFrame& frame) {
  core::TriangleMesh m;
  m.vertices.reserve(2 * dom.points.size());
  for (const auto& [c, k] : dom.points) {
    const Column& col = cols[c];
    const double rho = col.rho[k], h = half_height(col.slope, rho);
    const double x = rho * std::cos(col.phi), y = rho * std::sin(col.phi);
    m.vertices.push_back(frame.world(Vec3(x, y, col.z + h)));
    m.vertices.push_back(frame.world(Vec3(x, y, col.z - h)));
  }
  std::unordered_set<std::uint64_t> edges;
  auto key = [](std::uint32_t a, std::uint32_t b) { return static_cast<std::uint64_t>(a) << 32 | b; };
  for (const auto& t : dom.triangles) {
    m.triangles.push_back({2 * t[0], 2 * t[1], 2 * t[2]});
    m.triangles.push_back({2 * t[0] + 1, 2 * t[2] + 1, 2 * t[1] + 1});
    for (int e = 0; e < 3; ++e) edges.insert(key(t[e], t[(e + 1) % 3]));
  }
  for (const auto& t : dom.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      if (edges.count(key(b, a))) continue;
      m.triangles.push_back({2 * a + 1, 2 * b + 1, 2 * b});
      m.triangles.push_back({2 * a + 1, 2 * b, 2 * a});
    }
  return m;
}

}  // namespace

ConoidSlab conoid_slab(const RuledSurface& s, const geom::Line& nodal_line, double thickness,
                       double chordal_error, double inner_radius, double hub_radius) {
  const RuledSurfaceSampling sampling = sample_ruled_surface(s, chordal_error);
  const AxisFrame frame(nodal_line);
  const std::vector<Generator> gens = generators_about(s, sampling.u, frame);
  const double step = sampling.t[1] - sampling.t[0];
  const HalfHeight half_height{0.5 * thickness, hub_radius};

  ConoidSlab out;
  const Sides sides = split_generators(s, gens, inner_radius, step);
  out.needs_hub = sides.needs_hub;
  if (out.needs_hub) set_hub_heights(gens, half_height, inner_radius, out);
  std::vector<Column> cols;
  Domain dom;
  triangulate_sides(sides, chordal_error, inner_radius, cols, dom);
  if (dom.triangles.empty()) return out;
  out.mesh = thickened(dom, cols, half_height, frame);
  return out;
}

}  // namespace screwmesh::mesh

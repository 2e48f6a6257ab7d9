// Bennett link parts: bosses, bars, pins and holes, fused by corefinement booleans.
#include "screwmesh/mesh/bennett_link_parts.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "screwmesh/geom/common_normal.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/geom/screw_frame.h"
#include "screwmesh/mesh/chordal_segments.h"
#include "screwmesh/mesh/lathe_mesh.h"
#include "screwmesh/mesh/mesh_union.h"
#include "screwmesh/mesh/rod_mesh.h"
#include "screwmesh/mesh/transform_mesh.h"

namespace screwmesh::mesh {
namespace {

using geom::Vec3;

// Bar rings start off the bosses' reference direction (no coincident vertex rays).
constexpr double kBarPhase = 0.3137;

std::string axis_field(int i) { return core::element("joint_axes", std::size_t(i)); }

geom::Line scaled(const geom::Line& l, double s) { return {l.direction, s * l.moment}; }

// Consecutive axes must be skew: parallel axes leave the common normal (the bar) undetermined,
// meeting axes leave no room for a bar. Tolerances relative to the longest link.
void check_axes(const std::array<geom::Line, 4>& axes, std::array<geom::CommonNormal, 4>& normals) {
  for (int i = 0; i < 4; ++i) {
    const auto& l = axes[i];
    if (!l.direction.allFinite() || !l.moment.allFinite() || std::abs(l.direction.norm() - 1) > 1e-9)
      throw core::InputError(axis_field(i), "not a line (finite unit direction and moment)");
  }
  double longest = 0;
  for (int i = 0; i < 4; ++i) {
    normals[i] = geom::common_normal(axes[i], axes[(i + 1) % 4], 1e-6);
    longest = std::max(longest, std::abs(normals[i].angle.du));
  }
  for (int i = 0; i < 4; ++i) {
    if (normals[i].parallel)
      throw core::InputError(axis_field(i), "parallel to joint axis " + std::to_string((i + 1) % 4) +
                                                ": a Bennett link needs skew axes");
    if (!(std::abs(normals[i].angle.du) > 1e-3 * longest))
      throw core::InputError(axis_field(i), "meets joint axis " + std::to_string((i + 1) % 4) +
                                                ": no room for the link's bar");
  }
}

LinkPartDimensions size_parts(const std::array<geom::CommonNormal, 4>& normals, const LinkPartOptions& o) {
  LinkPartDimensions d;
  double longest = 0;
  for (const auto& n : normals) longest = std::max(longest, std::abs(n.angle.du));
  d.scale = o.scale > 0 ? o.scale : 80.0 / longest;
  for (int i = 0; i < 4; ++i) d.link_lengths[i] = d.scale * std::abs(normals[i].angle.du);
  const double lmax = *std::max_element(d.link_lengths.begin(), d.link_lengths.end());
  const double lmin = *std::min_element(d.link_lengths.begin(), d.link_lengths.end());
  if (!(o.clearance >= 0)) throw core::InputError("clearance", "must be >= 0");
  d.clearance = o.clearance;
  d.chordal_error = o.chordal_error > 0 ? o.chordal_error : 0.05;
  d.boss_radius = o.boss_radius > 0 ? o.boss_radius : std::min(0.1 * lmax, 0.22 * lmin);
  d.boss_width = o.boss_width > 0 ? o.boss_width : 1.2 * d.boss_radius;
  d.pin_radius = o.pin_radius > 0 ? o.pin_radius : 0.45 * d.boss_radius;
  d.bar_radius = o.bar_radius > 0 ? o.bar_radius : 0.3 * d.boss_radius;
  d.axial_gap = o.axial_gap > 0 ? o.axial_gap : std::max(2 * d.clearance, 0.4);
  d.hole_radius = d.pin_radius + d.clearance;
  if (!(d.hole_radius < 0.85 * d.boss_radius))
    throw core::InputError("clearance", "pin radius + clearance leaves less than 15% of the boss as wall");
  if (!(d.bar_radius < 0.45 * d.boss_width))
    throw core::InputError("bar_radius", "must be below 0.45 x boss width");
  if (!(2 * d.boss_radius < lmin))
    throw core::InputError("boss_radius", "bosses of radius " + std::to_string(d.boss_radius) +
                                              " mm overlap on the shortest link (" + std::to_string(lmin) + " mm)");
  return d;
}

// The sides of the bosses along each axis: link i's boss at its start joint is on side s[i]
// (+1: along the axis direction), at its end joint on side e[i]; at a joint the two are opposite
// (s[i+1] = −e[i]). s[i] e[i] = sign(cos α_i) keeps the bar closest to perpendicular to both axes
// (its offset from the common normal is h |e u_{i+1} − s u_i| = h √(2 − 2 s e cos α)); around the
// loop this is possible when Π sign(cos α_i) = +1, as for Bennett's equal opposite twists.
void choose_sides(const std::array<geom::Line, 4>& axes, std::array<int, 4>& s, std::array<int, 4>& e) {
  s[0] = 1;
  for (int i = 0; i < 4; ++i) {
    const double c = axes[i].direction.dot(axes[(i + 1) % 4].direction);
    e[i] = i == 3 ? -s[0] : s[i] * (c >= 0 ? 1 : -1);
    if (i < 3) s[i + 1] = -e[i];
  }
}

// Link i in three solids fused by one union: at joint i a boss with its pin turned as one
// profile; at joint i+1 a boss with the hole, turned as a ring (the hole polygon circumscribes the
// circle of radius pin + clearance, so the inscribed pin polygon keeps the full clearance at every
// angle); and the bar, from the pin boss's centre to inside the ring's wall, so that no boolean
// difference is needed and the hole stays clear.
core::TriangleMesh build_link(int i, const std::array<geom::Line, 4>& axes_mm, const std::array<Vec3, 4>& joint_point,
                              const std::array<int, 4>& s, const std::array<int, 4>& e, const LinkPartDimensions& d) {
  const int j = (i + 1) % 4;
  const double w = d.boss_width, h = 0.5 * (d.axial_gap + w);
  const Vec3 t = -s[i] * axes_mm[i].direction;    // at joint i, from this link's boss toward the mate's
  const Vec3 uj = axes_mm[j].direction;
  const Vec3 p = joint_point[i] - h * t;          // pin boss centre
  const Vec3 q = joint_point[j] + e[i] * h * uj;  // ring centre
  const int n_boss = circle_segments(d.boss_radius, d.chordal_error, 12);
  const int n_hole = std::max(n_boss, circle_segments(d.hole_radius, d.chordal_error, 12));
  const int n_bar = circle_segments(d.bar_radius, d.chordal_error, 8);
  // The pin leaves the boss face towards the mate and ends 0.3 w beyond the mate's far face.
  const double tip = 2 * h + 0.8 * w;
  const core::TriangleMesh pin_boss = lathe_mesh(
      p, t, {{0, -0.5 * w}, {d.boss_radius, -0.5 * w}, {d.boss_radius, 0.5 * w}, {d.pin_radius, 0.5 * w},
             {d.pin_radius, tip}, {0, tip}}, n_boss);
  const double hole_vertex = d.hole_radius / std::cos(M_PI / n_hole);
  const core::TriangleMesh ring = lathe_mesh(
      q, uj, {{hole_vertex, -0.5 * w}, {d.boss_radius, -0.5 * w}, {d.boss_radius, 0.5 * w}, {hole_vertex, 0.5 * w}},
      n_hole);
  // The bar ends where its axis is at radius m from joint axis j, inside the ring's wall; its end
  // disc (radius bar_radius, across the bar) must stay inside the wall and between the ring's faces.
  const Vec3 dir = (p - q).normalized();
  const double cos_tau = std::sqrt(std::max(0.0, 1 - dir.dot(uj) * dir.dot(uj)));
  const double m = d.hole_radius + 0.35 * (d.boss_radius - d.hole_radius);
  if (!(cos_tau > 0.5) || !(std::hypot(m, d.bar_radius) < d.boss_radius * std::cos(M_PI / n_hole)) ||
      !(m * std::abs(dir.dot(uj)) / cos_tau + d.bar_radius < 0.5 * w))
    throw core::InputError(axis_field(j), "link " + std::to_string(i) + "'s bar meets its boss too steeply");
  const Vec3 bar_end = q + (m / cos_tau) * dir;
  return mesh_union({pin_boss, ring, rod_mesh(p, bar_end, d.bar_radius, n_bar, kBarPhase)});
}

}  // namespace

BennettLinkParts bennett_link_parts(const std::array<geom::Line, 4>& joint_axes, const LinkPartOptions& options) {
  std::array<geom::CommonNormal, 4> normals;
  check_axes(joint_axes, normals);
  BennettLinkParts parts;
  parts.axes = joint_axes;
  parts.dimensions = size_parts(normals, options);
  const LinkPartDimensions& d = parts.dimensions;
  std::array<geom::Line, 4> axes_mm;
  for (int i = 0; i < 4; ++i) axes_mm[i] = scaled(joint_axes[i], d.scale);
  // Joint i's reference point: midway between the feet of the two common normals on axis i (they
  // coincide in a Bennett linkage, whose offsets are zero).
  std::array<Vec3, 4> joint_point;
  for (int i = 0; i < 4; ++i)
    joint_point[i] = 0.5 * d.scale * (normals[i].foot_a + normals[(i + 3) % 4].foot_b);
  std::array<int, 4> s{}, e{};
  choose_sides(joint_axes, s, e);
  for (int i = 0; i < 4; ++i) parts.links[i] = build_link(i, axes_mm, joint_point, s, e, d);
  return parts;
}

geom::RigidTransform link_motion(const BennettLinkParts& parts, int link, const std::array<geom::Line, 4>& axes) {
  const int j = (link + 1) % 4;
  const auto from = geom::screw_frame(parts.axes[link], parts.axes[j]).to_world();
  const auto to = geom::screw_frame(axes[link], axes[j]).to_world();
  geom::RigidTransform m = to * from.inverse();
  m.translation *= parts.dimensions.scale;
  return m;
}

std::array<core::TriangleMesh, 4> posed_links(const BennettLinkParts& parts, const std::array<geom::Line, 4>& axes) {
  std::array<core::TriangleMesh, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = transform_mesh(parts.links[i], link_motion(parts, i, axes));
  return out;
}

}  // namespace screwmesh::mesh

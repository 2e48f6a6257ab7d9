// The links' convex parts: sizes, joint centres and sides, and the bars' routes.
#include "screwmesh/geom/link_layout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/geom/common_normal.h"
#include "screwmesh/geom/keel.h"

namespace screwmesh::geom {
namespace {

std::string axis_field(int i) { return core::element("joint_axes", std::size_t(i)); }

// The knee balls are a little wider than the bar, so that the rods' end discs lie strictly inside
// them (the booleans want no tangent faces).
constexpr double kKneeBall = 1.12;

std::array<CommonNormal, 4> checked_normals(const std::array<Line, 4>& axes) {
  for (int i = 0; i < 4; ++i) {
    const auto& l = axes[i];
    if (!l.direction.allFinite() || !l.moment.allFinite() || std::abs(l.direction.norm() - 1) > 1e-9)
      throw core::InputError(axis_field(i), "not a line (finite unit direction and moment)");
  }
  std::array<CommonNormal, 4> normals;
  double longest = 0;
  for (int i = 0; i < 4; ++i) {
    normals[i] = common_normal(axes[i], axes[(i + 1) % 4], 1e-6);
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
  return normals;
}

// Sides as straight bars want them: link i's boss at its start joint on side s[i], its ring at
// the end joint on side e[i] = s[i] sign(cos α_i), which keeps a straight bar closest to square
// to both axes (its slope off the common normal is h |e u_{i+1} − s u_i| = h √(2 − 2 s e cos α));
// around the loop this closes when Π sign(cos α_i) = +1, as for Bennett's equal opposite twists.
std::array<int, 4> straight_bar_sides(const std::array<Line, 4>& axes) {
  std::array<int, 4> s{1, 0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const double c = axes[i].direction.dot(axes[i + 1].direction);
    s[i + 1] = -s[i] * (c >= 0 ? 1 : -1);
  }
  return s;
}

// v turned by angle about the unit axis u (v ⊥ u).
Vec3 turned(const Vec3& v, const Vec3& u, double angle) { return std::cos(angle) * v + std::sin(angle) * u.cross(v); }

// The unit direction of v square to u.
Vec3 square_to(const Vec3& v, const Vec3& u) { return (v - v.dot(u) * u).normalized(); }

// The keel of link i's boss (end 0, at joint i) or ring (end 1, at joint i+1) of axis u.
std::array<Vec3, 2> joint_keel(const LinkLayout& l, int i, int end, const Vec3& u) {
  const Vec3& down = l.design.down[i];
  if (down.isZero()) return {Vec3::Zero(), Vec3::Zero()};
  const double r = l.sizes.boss_radius, depth = l.design.flat_depth[i][end];
  return depth > 0 ? flat_keel(r, u, down, depth) : pointed_keel(r, u, down);
}

// A bolted joint's hardware, on link i's side: the screw's shank through both holes, the head
// on its washer beyond link i's boss, the middle washer between the bosses, and the nut on its
// washer (with the screw's two pitches beyond) beyond the mate's ring. Round envelopes: the
// nut's across its corners.
void add_hardware(LinkLayout& l, int i, const Vec3& toward_boss, double outer) {
  const KitHardware& h = *l.sizes.bolt;
  const Vec3 c = l.centre[i];
  const double g = l.sizes.axial_clearance, washer = 0.5 * h.washer_outer;
  auto& pieces = l.links[i];
  const auto add = [&](double from, double to, double r) {
    pieces.push_back({ConvexPart::cylinder(c + from * toward_boss, c + to * toward_boss, r), LinkPieceKind::hardware, i});
  };
  add(-0.5 * g, 0.5 * g, washer);
  add(outer, outer + h.washer_thickness + h.head_height, std::max(washer, 0.5 * h.head_diameter));
  add(-outer, -outer - h.washer_thickness - h.nut_height - 2 * h.pitch, std::max(washer, 0.5 * h.nut_corners));
  add(-outer, outer, 0.5 * h.screw_diameter);
}

void add_joint_pieces(LinkLayout& l, int i) {
  const LinkSizes& z = l.sizes;
  const Vec3 u = l.axes[i].direction;
  const int s = l.design.pin_side[i];
  const double w = z.boss_width, g = z.axial_clearance, h = 0.5 * (g + w);
  const Vec3 p = l.centre[i] + s * h * u;
  auto& pieces = l.links[i];
  ConvexPart boss = ConvexPart::cylinder(p - 0.5 * w * u, p + 0.5 * w * u, z.boss_radius);
  boss.keel = joint_keel(l, i, 0, u);
  pieces.push_back({boss, LinkPieceKind::boss, i});
  const Vec3 toward_mate = -s * u;
  if (z.bolt) {
    add_hardware(l, i, -toward_mate, 0.5 * g + w);
  } else {
    // Beyond the mate's ring (its far face at g/2 + w from the centre) an axial clearance, then the head.
    const double head_start = 0.5 * g + w + g, head_end = head_start + z.head_length;
    pieces.push_back({ConvexPart::cylinder(p, l.centre[i] + head_end * toward_mate, z.pin_radius), LinkPieceKind::pin, i});
    pieces.push_back({ConvexPart::cylinder(l.centre[i] + head_start * toward_mate, l.centre[i] + head_end * toward_mate,
                                           z.head_radius),
                      LinkPieceKind::head, i});
  }
  const int j = (i + 1) % 4;
  const Vec3 uj = l.axes[j].direction;
  const Vec3 q = l.centre[j] - l.design.pin_side[j] * h * uj;
  ConvexPart ring = ConvexPart::cylinder(q - 0.5 * w * uj, q + 0.5 * w * uj, z.boss_radius);
  ring.keel = joint_keel(l, i, 1, uj);
  l.links[i].push_back({ring, LinkPieceKind::ring, j});
}

// Where the bar stops, at radius m from axis j inside the ring's wall: its end disc (radius
// bar_radius, square to the bar) must stay inside the wall and between the ring's faces.
Vec3 bar_end(const LinkLayout& l, int i, const Vec3& q, const Vec3& from) {
  const LinkSizes& z = l.sizes;
  const Vec3 uj = l.axes[(i + 1) % 4].direction;
  const Vec3 dir = (from - q).normalized();
  const double cos_tau = std::sqrt(std::max(0.0, 1 - dir.dot(uj) * dir.dot(uj)));
  const double m = z.hole_radius + 0.35 * (z.boss_radius - z.hole_radius);
  if (!(cos_tau > 0.5) || !(std::hypot(m, z.bar_radius) < z.boss_radius * std::cos(M_PI / 24)) ||
      !(m * std::abs(dir.dot(uj)) / cos_tau + z.bar_radius < 0.5 * z.boss_width))
    throw core::InputError("design", "link " + std::to_string(i + 1) + "'s bar meets its ring too steeply");
  return q + (m / cos_tau) * dir;
}

void add_bar(LinkLayout& l, int i) {
  const int j = (i + 1) % 4;
  const LinkSizes& z = l.sizes;
  const double h = 0.5 * (z.axial_clearance + z.boss_width);
  const Vec3 ui = l.axes[i].direction, uj = l.axes[j].direction;
  const Vec3 p = l.centre[i] + l.design.pin_side[i] * h * ui;
  const Vec3 q = l.centre[j] - l.design.pin_side[j] * h * uj;
  const BarRoute& r = l.design.route[i];
  auto& bar = l.bar[i];
  bar = {p};
  if (r.reach > 0) {
    // Away from the mate: link i's boss is on side pin_side[i] of joint i, its ring on the other
    // side of joint i+1 from link i+1's boss.
    bar.push_back(p + r.reach * turned(square_to(q - p, ui), ui, r.turn_start) + l.design.pin_side[i] * r.lift_start * ui);
    bar.push_back(q + r.reach * turned(square_to(p - q, uj), uj, r.turn_end) - l.design.pin_side[j] * r.lift_end * uj);
  }
  bar.push_back(q);
  l.bar_end[i] = bar_end(l, i, q, bar[bar.size() - 2]);
  auto& pieces = l.links[i];
  const std::size_t n = bar.size();
  const Vec3& down = l.design.down[i];
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Vec3 a = bar[k], b = k + 2 == n ? l.bar_end[i] : bar[k + 1];
    const bool middle = k > 0 && k + 2 < n;
    ConvexPart rod = middle ? ConvexPart::capsule(a, b, z.bar_radius) : ConvexPart::cylinder(a, b, z.bar_radius);
    // Every rod's keel as deep as its knees' (kKneeBall bar radii), straight down: where a rod
    // meets a knee their keels end at one point, and the knee's tip hangs below no rod.
    if (!down.isZero()) {
      const double reach = kKneeBall * z.bar_radius / std::sin(kKeelSteepness);
      rod.keel = {reach * down, reach * down};
    }
    pieces.push_back({rod, LinkPieceKind::bar, -1});
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    ConvexPart knee = ConvexPart::capsule(bar[k], bar[k], kKneeBall * z.bar_radius);
    if (!down.isZero()) knee.keel = pointed_keel(knee.radius, Vec3::Zero(), down);
    pieces.push_back({knee, LinkPieceKind::bar, -1});
  }
}

// Laid out for a print, the upper one of link i's boss and ring would start its keel's lowest
// edge in mid-air: its keel narrows on down to a tip on the bar's axis (ConvexPart::keel_tip),
// so that the bar, printed first, carries it — at the first point along the bar that lies within
// 44° of straight below the keel's edge, so that the hull still faces down at most 45°. Left
// pointed where the bar leaves more shallowly (the print's analysis then finds the island).
// The index in link i's pieces of the higher of its boss and ring, laid out for a print.
std::size_t upper_joint_piece(const LinkLayout& l, int i) {
  const Vec3& down = l.design.down[i];
  const auto& pieces = l.links[i];
  std::size_t upper = pieces.size();
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if ((pieces[k].kind == LinkPieceKind::boss || pieces[k].kind == LinkPieceKind::ring) &&
        (upper == pieces.size() || pieces[k].part.centre().dot(down) < pieces[upper].part.centre().dot(down)))
      upper = k;
  return upper;
}

void feed_keel(LinkLayout& l, int i) {
  const Vec3& down = l.design.down[i];
  if (down.isZero()) return;
  LinkPiece* upper = &l.links[i][upper_joint_piece(l, i)];
  if (upper->part.keel[0] != upper->part.keel[1]) return;  // cut flat: it stands
  const Vec3 c = upper->part.centre();
  const Vec3 apex = c + upper->part.keel[0];
  // The bar from this piece on: its polyline from the piece's end, the ring's stopping in its wall.
  std::vector<Vec3> path = l.bar[i];
  if (upper->kind == LinkPieceKind::ring) {
    std::reverse(path.begin(), path.end());
    path.front() = l.bar_end[i];
  }
  // The tip at least half the piece's width below the keel's line, so that the faces from the
  // line's ends down to the tip are at least as steep as 45° too.
  const double below = 0.5 * (upper->part.b - upper->part.a).norm();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec3 d = path[k + 1] - path[k];
    for (double s = 0; s <= 1.0; s += 0.01) {
      const Vec3 x = path[k] + s * d, to = x - apex;
      if (to.dot(down) >= below && to.dot(down) >= std::cos(44.0 * core::kRadiansPerDegree) * to.norm()) {
        upper->part.keel[1] = x - c;
        upper->part.keel_tip = true;
        return;
      }
    }
  }
}

}  // namespace

LinkSizes size_links(const std::array<double, 4>& lengths, const LinkSizeOptions& o) {
  LinkSizes z;
  z.link_lengths = lengths;
  const double lmax = *std::max_element(lengths.begin(), lengths.end());
  const double lmin = *std::min_element(lengths.begin(), lengths.end());
  const double f = LinkSizes::kMinFeature;
  if (!(o.clearance >= 0)) throw core::InputError("clearance", "must be >= 0");
  if (!(o.axial_clearance > 0)) throw core::InputError("axial_clearance", "must be > 0");
  z.clearance = o.clearance;
  z.axial_clearance = o.axial_clearance;
  z.boss_radius = o.boss_radius > 0 ? o.boss_radius : std::min(0.1 * lmax, 0.22 * lmin);
  z.boss_width = o.boss_width > 0 ? o.boss_width : 1.2 * z.boss_radius;
  z.pin_radius = o.pin_radius > 0 ? o.pin_radius : 0.45 * z.boss_radius;
  z.bar_radius = o.bar_radius > 0 ? o.bar_radius : 0.3 * z.boss_radius;
  z.hole_radius = z.pin_radius + z.clearance;
  z.head_radius = std::min(z.boss_radius, z.hole_radius + std::max(f, 0.3 * (z.boss_radius - z.hole_radius)));
  z.head_length = std::max(f, 0.3 * z.boss_width);
  if (!(2 * z.pin_radius >= f)) throw core::InputError("pin_radius", "pins thinner than 0.8 mm do not print");
  if (!(z.boss_radius - z.hole_radius >= std::max(f, 0.15 * z.boss_radius)))
    throw core::InputError("clearance", "pin radius + clearance leaves less than 0.8 mm (or 15%) of the boss as wall");
  if (!(2 * z.bar_radius >= f)) throw core::InputError("bar_radius", "bars thinner than 0.8 mm do not print");
  if (!(z.bar_radius < 0.45 * z.boss_width)) throw core::InputError("bar_radius", "must be below 0.45 x boss width");
  if (!(2 * z.boss_radius < lmin))
    throw core::InputError("boss_radius", "bosses of radius " + core::short_number(z.boss_radius) +
                                              " mm overlap on the shortest link (" + core::short_number(lmin) + " mm)");
  return z;
}

LinkSizes bolted_sizes(const LinkSizes& sizes, const KitHardware& bolt) {
  LinkSizes z = sizes;
  z.bolt = bolt;
  z.axial_clearance = bolt.washer_thickness;
  z.clearance = 0.5 * (bolt.hole_diameter - bolt.screw_diameter);
  z.pin_radius = 0.5 * bolt.screw_diameter;
  z.hole_radius = 0.5 * bolt.hole_diameter;
  z.head_radius = z.head_length = 0;
  if (!(z.boss_radius - z.hole_radius >= LinkSizes::kMinFeature))
    throw core::InputError("kit_screw", bolt.size + " holes (" + core::short_number(bolt.hole_diameter) +
                                            " mm) leave bosses of radius " + core::short_number(z.boss_radius) +
                                            " mm less than 0.8 mm of wall");
  return z;
}

bool bars_rise(const LinkLayout& l) {
  for (int i = 0; i < 4; ++i) {
    const Vec3 up = -l.design.down[i];
    if (up.isZero()) continue;
    const auto& bar = l.bar[i];
    const double sense = bar.back().dot(up) >= bar.front().dot(up) ? 1.0 : -1.0;
    for (std::size_t k = 0; k + 1 < bar.size(); ++k)
      if (sense * (bar[k + 1] - bar[k]).dot(up) < -1e-9) return false;
  }
  return true;
}

bool keels_fed(const LinkLayout& l) {
  for (int i = 0; i < 4; ++i) {
    if (l.design.down[i].isZero()) continue;
    if (!l.links[i][upper_joint_piece(l, i)].part.keel_tip) return false;
  }
  return true;
}

std::array<double, 4> link_lengths(const std::array<Line, 4>& axes) {
  const auto normals = checked_normals(axes);
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i) out[i] = std::abs(normals[i].angle.du);
  return out;
}

LinkLayout link_layout(const std::array<Line, 4>& axes, const LinkSizes& sizes, const LinkDesign& design) {
  const auto normals = checked_normals(axes);
  LinkLayout l;
  l.axes = axes;
  l.sizes = sizes;
  l.design = design;
  const auto sides = straight_bar_sides(axes);
  for (int k = 0; k < 4; ++k) {
    if (l.design.pin_side[k] == 0) l.design.pin_side[k] = sides[k];
    // The feet of the two common normals on axis k coincide in a Bennett linkage (zero offsets).
    l.foot[k] = 0.5 * (normals[k].foot_a + normals[(k + 3) % 4].foot_b);
    l.centre[k] = l.foot[k] + design.offset[k] * axes[k].direction;
  }
  for (int i = 0; i < 4; ++i) {
    add_joint_pieces(l, i);
    add_bar(l, i);
    feed_keel(l, i);
  }
  return l;
}

}  // namespace screwmesh::geom

#include "screwmesh/geom/link_solid.h"

namespace screwmesh::geom {
namespace {

// At joint i: boss, pin and head as one profile turned about axis i from the boss centre toward
// the mate, the head beyond the mate's ring by the axial clearance.
RevolvedProfile pin_boss(const LinkLayout& l, int i) {
  const LinkSizes& z = l.sizes;
  const int s = l.design.pin_side[i];
  const Vec3 u = l.axes[i].direction;
  const double w = z.boss_width, g = z.axial_clearance, h = 0.5 * (g + w);
  const double head_start = h + 0.5 * g + w + g, head_end = head_start + z.head_length;
  return {l.centre[i] + s * h * u, -s * u,
          {{0, -0.5 * w}, {z.boss_radius, -0.5 * w}, {z.boss_radius, 0.5 * w}, {z.pin_radius, 0.5 * w},
           {z.pin_radius, head_start}, {z.head_radius, head_start}, {z.head_radius, head_end}, {0, head_end}}};
}

// At joint i+1: the ring, an annulus of the boss's radius and width round the hole.
RevolvedProfile ring(const LinkLayout& l, int i) {
  const LinkSizes& z = l.sizes;
  const int j = (i + 1) % 4;
  const Vec3 u = l.axes[j].direction;
  const double w = z.boss_width, h = 0.5 * (z.axial_clearance + w);
  return {l.centre[j] - l.design.pin_side[j] * h * u, u,
          {{z.hole_radius, -0.5 * w, true}, {z.boss_radius, -0.5 * w}, {z.boss_radius, 0.5 * w}, {z.hole_radius, 0.5 * w, true}}};
}

}  // namespace

ExactSolid link_solid(const LinkLayout& l, int i) {
  ExactSolid s;
  const auto& bar = l.bar[i];
  const double r = l.sizes.bar_radius;
  for (std::size_t k = 0; k + 1 < bar.size(); ++k) {
    const Vec3 a = bar[k], b = k + 2 == bar.size() ? l.bar_end[i] : bar[k + 1];
    const Vec3 dir = (b - a).normalized();
    const Vec3 from = k > 0 ? Vec3(a - kKneeRun * r * dir) : a;
    const Vec3 to = k + 2 < bar.size() ? Vec3(b + kKneeRun * r * dir) : b;
    s.rods.push_back({from, to, r});
  }
  s.lathes = {pin_boss(l, i), ring(l, i)};
  return s;
}

}  // namespace screwmesh::geom

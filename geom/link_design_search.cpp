// The coordinate search over link designs (link_design_search.h).
#include "screwmesh/geom/link_design_search.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/geom/common_normal.h"

namespace screwmesh::geom {
namespace {


double wrapped(double theta) { return theta - 2 * M_PI * std::floor(theta / (2 * M_PI)); }

// One variable of the design and the values it may take.
struct Variable {
  std::function<void(LinkDesign&, double)> set;
  std::vector<double> values;
};

// r: the boss radius; span: the largest joint offset, in boss radii.
std::vector<Variable> variables(double r, double span) {
  std::vector<Variable> v;
  for (int k = 0; k < 4; ++k) {
    v.push_back({[k](LinkDesign& d, double x) { d.offset[k] = x; }, {}});
    for (double f = -span; f <= span + 1e-9; f += 0.5) v.back().values.push_back(f * r);
    v.push_back({[k](LinkDesign& d, double x) { d.pin_side[k] = int(x); }, {1, -1}});
  }
  for (int i = 0; i < 4; ++i) {
    v.push_back({[i](LinkDesign& d, double x) { d.route[i].reach = x; }, {0, 1.5 * r, 2 * r, 2.5 * r, 3 * r}});
    constexpr double deg = core::kRadiansPerDegree;
    const std::vector<double> turns{-90 * deg, -60 * deg, -30 * deg, 0, 30 * deg, 60 * deg, 90 * deg};
    v.push_back({[i](LinkDesign& d, double x) { d.route[i].turn_start = x; }, turns});
    v.push_back({[i](LinkDesign& d, double x) { d.route[i].turn_end = x; }, turns});
    const std::vector<double> lifts{0, 0.5 * r, r, 1.5 * r, 2 * r, 3 * r};
    v.push_back({[i](LinkDesign& d, double x) { d.route[i].lift_start = x; }, lifts});
    v.push_back({[i](LinkDesign& d, double x) { d.route[i].lift_end = x; }, lifts});
  }
  return v;
}

double bar_length(const LinkLayout& l) {
  double s = 0;
  for (const auto& bar : l.bar)
    for (std::size_t k = 1; k < bar.size(); ++k) s += (bar[k] - bar[k - 1]).norm();
  return s;
}

// The extent of a part along the unit direction n: [lowest, highest] of x·n over its points (a
// keeled part's by its support function).
std::array<double, 2> extent_along(const ConvexPart& p, const Vec3& n) {
  if (p.keeled()) return {p.support(-n).dot(n) - p.margin(), p.support(n).dot(n) + p.margin()};
  const double za = p.a.dot(n), zb = p.b.dot(n);
  const Vec3 axis = p.b - p.a;
  const double len = axis.norm();
  const double c = len > 0 ? std::abs(axis.dot(n)) / len : 1.0;
  const double r = p.rounded ? p.radius : p.radius * std::sqrt(std::max(0.0, 1 - c * c));
  return {std::min(za, zb) - r, std::max(za, zb) + r};
}

// Neighbours k−1 and k turn about axis k through a full turn relative to each other, so a plane
// square to axis k with all of link k (but its pin and head, inside link k−1's ring) on its side
// s_k and all of link k−1 (but that ring) on the other separates them at every angle. The slack
// (mm, < 0 when the plane does not separate) of the worst of the four joints.
double separating_plane_slack(const LinkLayout& l) {
  double worst = INFINITY;
  const double g = l.sizes.axial_clearance;
  for (int k = 0; k < 4; ++k) {
    const Vec3 u = l.axes[k].direction;
    const double level = l.centre[k].dot(u);
    const int s = l.design.pin_side[k];
    for (const int link : {k, (k + 3) % 4}) {
      const int side = link == k ? s : -s;
      for (const LinkPiece& p : l.links[link]) {
        if (p.joint == k) continue;  // the coaxial pieces: the joint's own gaps
        const auto z = extent_along(p.part, u);
        worst = std::min(worst, side > 0 ? z[0] - level - 0.5 * g : level - z[1] - 0.5 * g);
      }
    }
  }
  return worst;
}

class Search {
 public:
  Search(const BennettLinkage& linkage, const LinkSizes& sizes, const LinkDesignSearchOptions& o)
      : linkage_(linkage), sizes_(sizes), o_(o), build_(linkage.at(linkage.reference_angle).axes) {
    std::vector<double> theta;
    for (int k = 0; k < o.samples; ++k) theta.push_back(2 * M_PI * k / o.samples);
    // The flat poses (θ1 = 0, π) are where bars line up with the other joints (docs/link_design.md).
    for (const double flat : {0.0, M_PI})
      for (const double d : {0.0, 0.5, -0.5, 1.5, -1.5, 4.0, -4.0, 10.0, -10.0})
        theta.push_back(wrapped(flat + d * core::kRadiansPerDegree - linkage.reference_angle));
    for (const double t : theta) {
      const auto axes = linkage.at(linkage.reference_angle + t).axes;
      std::array<RigidTransform, 4> m;
      for (int i = 0; i < 4; ++i) m[i] = link_motion(build_, i, axes);
      motions_.push_back(m);
    }
  }

  // The sampled shortfall (mm summed over samples and pairs) below gap + margin, and the bars'
  // length; stops early once the shortfall passes `bound`.
  struct Score {
    double shortfall = INFINITY, length = INFINITY;
    bool operator<(const Score& o) const {
      return shortfall < o.shortfall - 1e-9 || (shortfall <= o.shortfall + 1e-9 && length < o.length - 1e-9);
    }
  };
  Score score(const LinkDesign& d, double bound) {
    ++tried_;
    LinkLayout layout;
    try {
      layout = link_layout(build_, sizes_, d);
    } catch (const core::InputError&) {
      return {};
    }
    // Laid out for a print, a dipping bar or an upper boss its bar does not carry starts in mid-air.
    if (!bars_rise(layout) || !keels_fed(layout)) return {};
    const double target = o_.clearance.gap + o_.margin;
    Score s{0.0, bar_length(layout)};
    const LinkPairDistances distances(layout);
    for (const auto& m : motions_) {
      for (const double dist : distances(m, target)) s.shortfall += std::max(0.0, target - dist);
      if (s.shortfall > bound) return s;
    }
    return s;
  }

  // Coordinate descent from d: each variable in turn takes its best value, until the sampled
  // measure has no shortfall (then the bars are shortened no further: the certificate decides).
  std::pair<LinkDesign, Score> descend(LinkDesign d, double span, std::size_t budget) {
    Score best = score(d, INFINITY);
    const auto vars = variables(sizes_.boss_radius, span);
    budget = std::min(o_.max_designs, tried_ + budget);
    for (int round = 0; round < o_.rounds && best.shortfall > 0; ++round) {
      bool improved = false;
      for (const Variable& v : vars) {
        for (const double x : v.values) {
          if (tried_ >= budget) return {d, best};
          LinkDesign c = d;
          v.set(c, x);
          const Score s = score(c, best.shortfall + 1e-9);
          if (s < best) best = s, d = c, improved = true;
        }
        if (best.shortfall <= 0) break;
      }
      if (!improved) break;
    }
    return {d, best};
  }

  // Joint sides and offsets whose separating planes have the most slack, by coordinate ascent
  // for each of the 16 side patterns, best first.
  std::vector<std::pair<double, LinkDesign>> separated(const LinkDesign& route, double span) {
    std::vector<std::pair<double, LinkDesign>> out;
    const double r = sizes_.boss_radius;
    for (int pattern = 0; pattern < 16; ++pattern) {
      LinkDesign d = route;
      for (int k = 0; k < 4; ++k) d.pin_side[k] = (pattern >> k) & 1 ? -1 : 1, d.offset[k] = 0;
      auto slack = [&](const LinkDesign& c) {
        try {
          return separating_plane_slack(link_layout(build_, sizes_, c));
        } catch (const core::InputError&) {
          return -double(INFINITY);
        }
      };
      double best = slack(d);
      for (int round = 0; round < 4; ++round)
        for (int k = 0; k < 4; ++k)
          for (double f = -span; f <= span + 1e-9; f += 0.25) {
            LinkDesign c = d;
            c.offset[k] = f * r;
            const double sc = slack(c);
            if (sc > best + 1e-9) best = sc, d = c;
          }
      out.push_back({best, d});
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    return out;
  }

  LinkDesignResult run();

 private:
  const BennettLinkage& linkage_;
  LinkSizes sizes_;
  LinkDesignSearchOptions o_;
  std::array<Line, 4> build_;
  std::vector<std::array<RigidTransform, 4>> motions_;
  std::size_t tried_ = 0;
};

double widest(const LinkClearance& c) {
  double w = 0;
  for (const auto& r : c.free_ranges) w = std::max(w, r[1] - r[0]);
  return w;
}

// The geometric cause where there is one: at a flat pose (θ1 = 0 or π) the feet line up
// (docs/link_design.md), and two opposite joint axes nearer than two bosses leave their bosses room
// only at long offsets along the axes. A nearly folded linkage (a ≈ b, α ≈ β) does that.
std::string flat_pose_cause(const BennettLinkage& l, const LinkSizes& z, double gap) {
  std::string why;
  for (const double flat : {0.0, M_PI}) {
    const auto axes = l.at(flat).axes;
    for (const int k : {0, 1}) {
      const double d = std::abs(common_normal(axes[k], axes[k + 2], 1e-9).angle.du);
      const double room = 2 * z.boss_radius + gap;
      if (d < room)
        why += (why.empty() ? "" : "; ") + std::string("at the flat pose θ1 = ") + core::short_number(flat * core::kDegreesPerRadian) +
               " deg joint axes " + std::to_string(k + 1) + " and " + std::to_string(k + 3) + " pass within " +
               core::short_number(d) + " mm, less than two bosses need side by side (" + core::short_number(room) + " mm)";
    }
  }
  return why;
}

std::string reason_of(const LinkClearance& c) {
  std::string why;
  for (std::size_t k = 0; k < c.blocking_links.size(); ++k) {
    why += (k ? "; " : "") + std::string("links ") + std::to_string(c.blocking_links[k][0] + 1) + " and " +
           std::to_string(c.blocking_links[k][1] + 1) + " come nearer than the clearance at " +
           core::short_number(c.blocking_theta[k] * core::kDegreesPerRadian) + " deg";
  }
  return why;
}

// From the best separating-plane starts, cranked and straight, with joint offsets up to 3.5 and
// then 5 boss radii (a wider span finds more, a narrower one smaller links), each descent is
// certified; the first full turn wins, else the widest certified free range.
LinkDesignResult Search::run() {
  LinkDesign straight, cranked;
  straight.down = cranked.down = o_.down;
  for (auto& r : cranked.route) r.reach = 2 * sizes_.boss_radius;
  LinkDesignResult best;
  double best_width = -1;
  for (const double span : {3.5, 5.0})
    for (const LinkDesign& route : {cranked, straight}) {
      const auto starts = separated(route, span);
      for (std::size_t k = 0; k < 2 && k < starts.size() && tried_ < o_.max_designs; ++k) {
        const auto [d, s] = descend(starts[k].second, span, o_.designs_per_descent);
        if (!std::isfinite(s.shortfall)) continue;
        LinkLayout layout = link_layout(build_, sizes_, d);
        LinkClearance c = link_clearance(linkage_, layout, o_.clearance);
        const double w = c.full_turn ? 4 * M_PI : widest(c);
        if (w > best_width) best_width = w, best = {d, std::move(layout), std::move(c), 0, ""};
        if (best.clearance.full_turn) {
          best.designs_tried = tried_;
          return best;
        }
      }
    }
  best.designs_tried = tried_;
  best.reason = reason_of(best.clearance);
  const std::string cause = flat_pose_cause(linkage_, sizes_, o_.clearance.gap);
  if (!cause.empty()) best.reason = cause + "; so " + best.reason;
  return best;
}

}  // namespace

LinkDesignResult search_link_design(const BennettLinkage& linkage, const LinkSizes& sizes,
                                    const LinkDesignSearchOptions& options) {
  return Search(linkage, sizes, options).run();
}

}  // namespace screwmesh::geom

// The certified sweep of the links' gaps over the input angle (link_clearance.h).
#include "screwmesh/geom/link_clearance.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "screwmesh/geom/convex_distance.h"
#include "screwmesh/geom/screw_frame.h"

namespace screwmesh::geom {
namespace {

constexpr std::array<std::array<int, 2>, 6> kPairs{{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}}};
constexpr double kTwoPi = 2 * M_PI;

int next(int k) { return (k + 1) % 4; }
int prev(int k) { return (k + 3) % 4; }

// How far a piece of link i reaches from what it turns about: its two joint axes, and its two joint
// centres (bounding ball centre's distance plus its radius) — all fixed on the link.
struct Reach {
  std::array<double, 2> axis{};    // from axis i, axis i+1
  std::array<double, 2> centre{};  // from centre i, centre i+1
};

double distance_to_line(const Vec3& x, const Line& l) { return (x.cross(l.direction) - l.moment).norm(); }

// The pieces of one link at the build pose, with their reaches.
struct PlannedLink {
  std::vector<ConvexPart> part;
  std::vector<Reach> reach;
};

// Two links' pieces to measure: all pairs but the coaxial ones at a common joint.
struct PlannedPair {
  int i = 0, j = 0;
  std::vector<std::array<int, 2>> pieces;
};

// At a common joint k the ring of the link that ends there turns about axis k round the pin,
// boss and head of the link that starts there: their gaps are the joint's clearances.
PlannedPair measured_pieces(const LinkLayout& layout, int i, int j) {
  PlannedPair pp{i, j, {}};
  const int shared = next(i) == j ? j : next(j) == i ? i : -1;
  const auto& pi = layout.links[i], &pj = layout.links[j];
  for (std::size_t p = 0; p < pi.size(); ++p)
    for (std::size_t q = 0; q < pj.size(); ++q) {
      if (shared >= 0 && pi[p].joint == shared && pj[q].joint == shared) continue;
      pp.pieces.push_back({int(p), int(q)});
    }
  return pp;
}

struct Evaluation {
  double lower = INFINITY;    // certified over the interval
  double upper = INFINITY;    // at the midpoint
  double blocked = 0.0;       // half-width about the midpoint certainly nearer than the gap
};

class Sweep {
 public:
  Sweep(const BennettLinkage& linkage, const LinkLayout& layout, const LinkClearanceOptions& o)
      : linkage_(linkage), layout_(layout), o_(o) {
    for (int i = 0; i < 4; ++i) plan_link(i);
    for (const auto& p : kPairs) plan_pair(p[0], p[1]);
    for (int k = 0; k < 4; ++k) link_span_[k] = (layout.centre[k] - layout.centre[next(k)]).norm();
  }

  LinkClearance run();

 private:
  struct Interval {
    double a, b;
    unsigned pending;  // bit p: pair p not yet certified here
  };
  struct Record {
    double lower;
    int pair;
    double a, b;
    bool operator>(const Record& r) const { return lower > r.lower; }
  };

  void plan_link(int i);
  void plan_pair(int i, int j);
  std::array<RigidTransform, 4> motions_at(double theta) const;
  std::array<double, 4> rates_over(double a, double b) const;
  double speed(int link, int piece, int other, const std::array<double, 4>& rate) const;
  Evaluation evaluate(int pair, const std::array<RigidTransform, 4>& m, const std::array<double, 4>& rate,
                      double half, double threshold);
  void process(const Interval& iv, std::vector<Interval>& stack);
  void refine_least(LinkClearance& out);
  bool in_free(double a, double b) const;

  const BennettLinkage& linkage_;
  const LinkLayout& layout_;
  LinkClearanceOptions o_;
  std::array<PlannedLink, 4> links_;
  std::vector<PlannedPair> pairs_;
  std::array<double, 4> link_span_{};
  std::vector<std::array<double, 2>> free_;
  std::vector<Record> records_;
  std::array<double, 6> blocked_at_{};
  std::array<bool, 6> blocked_{};
  std::size_t queries_ = 0, undecided_ = 0;
};

void Sweep::plan_link(int i) {
  PlannedLink& pl = links_[i];
  for (const LinkPiece& piece : layout_.links[i]) {
    const Vec3 c = piece.part.centre();
    const double r = piece.part.bounding_radius();
    pl.part.push_back(piece.part);
    pl.reach.push_back({{distance_to_line(c, layout_.axes[i]) + r, distance_to_line(c, layout_.axes[next(i)]) + r},
                        {(c - layout_.centre[i]).norm() + r, (c - layout_.centre[next(i)]).norm() + r}});
  }
}

void Sweep::plan_pair(int i, int j) { pairs_.push_back(measured_pieces(layout_, i, j)); }

std::array<RigidTransform, 4> Sweep::motions_at(double theta) const {
  const auto axes = linkage_.at(linkage_.reference_angle + theta).axes;
  std::array<RigidTransform, 4> m;
  for (int i = 0; i < 4; ++i) m[i] = link_motion(layout_.axes, i, axes);
  return m;
}

std::array<double, 4> Sweep::rates_over(double a, double b) const {
  const double t0 = linkage_.reference_angle;
  return {1.0, joint_rate_bound(linkage_, 1, t0 + a, t0 + b), 1.0, joint_rate_bound(linkage_, 3, t0 + a, t0 + b)};
}

// A bound on the speed (mm per radian of θ1) of any point of piece `piece` of `link` relative to
// link `other`: over the one joint between neighbours, or the cheaper of the two two-joint chains
// between opposite links (the far joint's reach through the middle link's span).
double Sweep::speed(int link, int piece, int other, const std::array<double, 4>& rate) const {
  const Reach& r = links_[link].reach[size_t(piece)];
  if (next(link) == other) return rate[next(link)] * r.axis[1];
  if (prev(link) == other) return rate[link] * r.axis[0];
  const double forward = rate[next(link)] * r.axis[1] + rate[next(next(link))] * (r.centre[1] + link_span_[next(link)]);
  const double backward = rate[link] * r.axis[0] + rate[prev(link)] * (r.centre[0] + link_span_[prev(link)]);
  return std::min(forward, backward);
}

Evaluation Sweep::evaluate(int pair, const std::array<RigidTransform, 4>& m, const std::array<double, 4>& rate,
                           double half, double threshold) {
  const PlannedPair& pp = pairs_[size_t(pair)];
  Evaluation e;
  for (const auto& [p, q] : pp.pieces) {
    const ConvexPart a = m[pp.i] * links_[pp.i].part[size_t(p)];
    const ConvexPart b = m[pp.j] * links_[pp.j].part[size_t(q)];
    const double v = std::min(speed(pp.i, p, pp.j, rate), speed(pp.j, q, pp.i, rate));
    const double centres = (a.centre() - b.centre()).norm();
    const double quick = centres - a.bounding_radius() - b.bounding_radius();
    e.upper = std::min(e.upper, centres);
    if (quick - half * v >= threshold) {
      e.lower = std::min(e.lower, quick - half * v);
      continue;
    }
    ++queries_;
    const ConvexDistance d = convex_distance(a, b, 1e-4);
    e.lower = std::min(e.lower, d.lower - half * v);
    e.upper = std::min(e.upper, d.upper);
    if (d.upper < o_.gap) e.blocked = std::max(e.blocked, (o_.gap - d.upper) / v);
  }
  return e;
}

void Sweep::process(const Interval& iv, std::vector<Interval>& stack) {
  const double mid = 0.5 * (iv.a + iv.b), half = 0.5 * (iv.b - iv.a);
  const auto m = motions_at(mid);
  const auto rate = rates_over(iv.a, iv.b);
  unsigned pending = iv.pending;
  double blocked = 0.0;
  for (int p = 0; p < 6; ++p) {
    if (!(pending & (1u << p))) continue;
    const Evaluation e = evaluate(p, m, rate, half, o_.gap);
    if (e.lower >= o_.gap) {
      pending &= ~(1u << p);
      records_.push_back({e.lower, p, iv.a, iv.b});
    } else if (e.blocked > 0) {
      blocked = std::max(blocked, e.blocked);
      if (!blocked_[size_t(p)]) blocked_[size_t(p)] = true, blocked_at_[size_t(p)] = mid;
    }
  }
  if (!pending) {
    free_.push_back({iv.a, iv.b});
  } else if (blocked > 0) {
    if (mid - blocked > iv.a) stack.push_back({iv.a, mid - blocked, pending});
    if (mid + blocked < iv.b) stack.push_back({mid + blocked, iv.b, pending});
  } else if (iv.b - iv.a < o_.resolution) {
    ++undecided_;
  } else {
    stack.push_back({mid, iv.b, pending});
    stack.push_back({iv.a, mid, pending});
  }
}

bool Sweep::in_free(double a, double b) const {
  for (const auto& f : free_)
    if (f[0] < b && a < f[1]) return true;
  return false;
}

// Splits the interval of the least certified gap until the gap's bound is within `refine` of
// the distance at its midpoint (a best-first search over intervals, so at most a few dozen splits).
void Sweep::refine_least(LinkClearance& out) {
  std::priority_queue<Record, std::vector<Record>, std::greater<>> queue;
  for (const Record& r : records_)
    if (in_free(r.a, r.b)) queue.push(r);
  for (int step = 0; step < 2000 && !queue.empty(); ++step) {
    const Record r = queue.top();
    queue.pop();
    const double mid = 0.5 * (r.a + r.b);
    const auto m = motions_at(mid);
    const Evaluation at_mid = evaluate(r.pair, m, rates_over(mid, mid), 0.0, r.lower + 10 * o_.refine);
    if (at_mid.upper - r.lower <= o_.refine || r.b - r.a < o_.resolution) {
      out.least = {r.lower, mid, kPairs[size_t(r.pair)]};
      return;
    }
    for (const auto& [a, b] : {std::array<double, 2>{r.a, mid}, std::array<double, 2>{mid, r.b}}) {
      if (!in_free(a, b)) continue;
      const double half = 0.5 * (b - a);
      const Evaluation e = evaluate(r.pair, motions_at(a + half), rates_over(a, b), half, r.lower + 10 * o_.refine);
      queue.push({std::max(r.lower, e.lower), r.pair, a, b});
    }
  }
  if (!queue.empty()) out.least = {queue.top().lower, 0.5 * (queue.top().a + queue.top().b), kPairs[size_t(queue.top().pair)]};
}

LinkClearance Sweep::run() {
  std::vector<Interval> stack;
  constexpr int kStart = 64;  // first intervals; each is split as far as it needs
  for (int k = kStart - 1; k >= 0; --k) stack.push_back({kTwoPi * k / kStart, kTwoPi * (k + 1) / kStart, 0x3Fu});
  while (!stack.empty()) {
    const Interval iv = stack.back();
    stack.pop_back();
    process(iv, stack);
  }
  std::sort(free_.begin(), free_.end());
  std::vector<std::array<double, 2>> merged;
  for (const auto& f : free_) {
    if (!merged.empty() && f[0] - merged.back()[1] < 1e-12) merged.back()[1] = std::max(merged.back()[1], f[1]);
    else merged.push_back(f);
  }
  free_ = merged;
  LinkClearance out;
  out.full_turn = merged.size() == 1 && merged[0][0] <= 0 && merged[0][1] >= kTwoPi;
  if (!out.full_turn && merged.size() > 1 && merged.front()[0] <= 0 && merged.back()[1] >= kTwoPi) {
    merged.back()[1] = kTwoPi + merged.front()[1];  // the range across the seam, once
    merged.erase(merged.begin());
  }
  out.free_ranges = merged;
  for (int p = 0; p < 6; ++p)
    if (blocked_[size_t(p)]) {
      out.blocking_links.push_back(kPairs[size_t(p)]);
      out.blocking_theta.push_back(blocked_at_[size_t(p)]);
    }
  if (!free_.empty()) refine_least(out);
  out.distance_queries = queries_;
  out.undecided = undecided_;
  return out;
}

}  // namespace

LinkPairDistances::LinkPairDistances(const LinkLayout& layout) {
  for (int i = 0; i < 4; ++i) {
    for (const LinkPiece& p : layout.links[i]) parts_[i].push_back(p.part);
    if (parts_[i].size() > kMaxPieces) throw std::logic_error("LinkPairDistances: a link of more than 16 pieces");
  }
  for (std::size_t k = 0; k < kPairs.size(); ++k) pieces_[k] = measured_pieces(layout, kPairs[k][0], kPairs[k][1]).pieces;
}

std::array<double, 6> LinkPairDistances::operator()(const std::array<RigidTransform, 4>& motions, double enough) const {
  std::array<std::array<ConvexPart, kMaxPieces>, 4> posed;  // on the stack: this runs ~10⁵ times a search
  for (int i = 0; i < 4; ++i)
    for (std::size_t p = 0; p < parts_[i].size(); ++p) posed[i][p] = motions[i] * parts_[i][p];
  std::array<double, 6> out{};
  for (std::size_t k = 0; k < kPairs.size(); ++k) {
    double least = enough;
    for (const auto& [p, q] : pieces_[k]) {
      const ConvexPart& a = posed[kPairs[k][0]][size_t(p)];
      const ConvexPart& b = posed[kPairs[k][1]][size_t(q)];
      if ((a.centre() - b.centre()).norm() - a.bounding_radius() - b.bounding_radius() >= least) continue;
      least = std::min(least, convex_distance(a, b, 0.05).upper);
    }
    out[k] = least;
  }
  return out;
}

double joint_rate_bound(const BennettLinkage& l, int joint, double theta_a, double theta_b) {
  if (joint % 2 == 0) return 1.0;
  const double s = std::sin(0.5 * (l.beta + l.alpha)), d = std::sin(0.5 * (l.beta - l.alpha));
  auto rate = [&](double x) { return std::abs(s * d) / (s * s * std::cos(x) * std::cos(x) + d * d * std::sin(x) * std::sin(x)); };
  const double xa = 0.5 * theta_a, xb = 0.5 * theta_b;
  double best = std::max(rate(xa), rate(xb));
  // Between the extremes of cos² (x = nπ/2) the rate is monotone: add those inside [xa, xb].
  for (double n = std::ceil(xa / (0.5 * M_PI)); n * 0.5 * M_PI <= xb; n += 1) best = std::max(best, rate(n * 0.5 * M_PI));
  return best;
}

RigidTransform link_motion(const std::array<Line, 4>& build_axes, int link, const std::array<Line, 4>& axes) {
  const int j = next(link);
  return screw_frame(axes[link], axes[j]).to_world() * screw_frame(build_axes[link], build_axes[j]).to_world().inverse();
}

LinkClearance link_clearance(const BennettLinkage& linkage, const LinkLayout& layout, const LinkClearanceOptions& options) {
  return Sweep(linkage, layout, options).run();
}

}  // namespace screwmesh::geom

#include "screwmesh/geom/bennett_linkage.h"

#include <cmath>

#include "screwmesh/geom/bennett_tetrahedron.h"
#include "screwmesh/geom/common_normal.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"

namespace screwmesh::geom {

namespace {

double wrap(double x) { return std::remainder(x, 2.0 * M_PI); }  // to [−π, π]

// One Denavit-Hartenberg step with zero offset: Rz(θ) Tx(a) Rx(α).
RigidTransform dh_step(double theta, double a, double alpha) {
  const Mat3 rz = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  return {rz * Eigen::AngleAxisd(alpha, Vec3::UnitX()).toRotationMatrix(), rz * Vec3(a, 0, 0)};
}

// The link from joint axis zi to zj: DH direction x (foot on zi → foot on zj), length ≥ 0, twist.
struct Link {
  Vec3 from, to, x;
  double length = 0.0, twist = 0.0;
};

// InputError names `field`, the argument of zj.
Link link_between(const Line& zi, const Line& zj, double scale, double tol, const char* field) {
  const CommonNormal n = common_normal(zi, zj);
  if (n.parallel) throw core::InputError(field, "consecutive joint axes are parallel: not a Bennett linkage");
  const double d = n.angle.du;
  if (std::abs(d) <= tol * scale) throw core::InputError(field, "consecutive joint axes meet: not a Bennett linkage");
  const double sign = d > 0 ? 1.0 : -1.0;
  return {n.foot_a, n.foot_b, sign * n.normal.direction, std::abs(d), sign * n.angle.re};
}

// Signed angle from u to v about the unit axis z (u, v ⟂ z).
double angle_about(const Vec3& u, const Vec3& v, const Vec3& z) { return std::atan2(u.cross(v).dot(z), u.dot(v)); }

}  // namespace

BennettLinkage BennettLinkage::from_parameters(double a, double alpha, double b, double beta,
                                               const RigidTransform& base, double tol) {
  const std::array<std::pair<const char*, double>, 4> args = {{{"a", a}, {"alpha", alpha}, {"b", b}, {"beta", beta}}};
  for (const auto& [name, x] : args)
    if (!std::isfinite(x)) throw core::InputError(name, "non-finite link length or twist");
  if (a <= 0.0 || b <= 0.0) throw core::InputError(a <= 0.0 ? "a" : "b", "link lengths must be positive");
  const double sa = std::sin(alpha), sb = std::sin(beta);
  if (std::abs(sa) <= tol || std::abs(sb) <= tol)
    throw core::InputError(std::abs(sa) <= tol ? "alpha" : "beta",
                           "a twist is 0 or 180°: a planar or spherical 4R, not a Bennett linkage");
  const double violation = std::abs(b * sa - a * sb) / std::max(a, b);
  if (violation > tol)  // eq. (2.2): sin α / a = sin β / b
    throw core::InputError("b", "Bennett's condition sin α / a = sin β / b fails (sin α / a = " + core::short_number(sa / a) +
                                ", sin β / b = " + core::short_number(sb / b) + ")");
  if (std::abs(std::sin(0.5 * (beta - alpha))) <= tol)
    throw core::InputError("beta", "α = β (so a = b): the loop is folded, V lies on G");
  return {a, alpha, b, beta, base, 0.0};
}

BennettLinkage BennettLinkage::from_dyads(const Line& g, const Line& w, const Line& h, const Line& v, double tol) {
  static constexpr std::array<const char*, 4> kJoint = {"g", "w", "v", "h"};  // the loop's order
  const double scale = std::max({1.0, g.point().norm(), w.point().norm(), h.point().norm(), v.point().norm()});
  // A revolute axis has no sense of its own: pick the senses of V and H that make opposite twists
  // agree and keep the sign of eq. (2.2) (G and W keep theirs, which fix the sign of the input).
  const auto links = [&](int flips) {
    const std::array<Line, 4> j = {g, w, flips & 1 ? v.reversed() : v, flips & 2 ? h.reversed() : h};
    std::array<Link, 4> l;
    for (int i = 0; i < 4; ++i) l[i] = link_between(j[i], j[(i + 1) % 4], scale, tol, kJoint[(i + 1) % 4]);
    return l;
  };
  const auto mismatch = [](const std::array<Link, 4>& l) {
    return std::abs(wrap(l[0].twist - l[2].twist)) + std::abs(wrap(l[1].twist - l[3].twist)) +
           std::abs(l[1].length * std::sin(l[0].twist) - l[0].length * std::sin(l[1].twist)) /
               std::max(l[0].length, l[1].length);
  };
  std::array<Link, 4> l = links(0);
  for (int flips = 1; flips < 4; ++flips) {
    const auto m = links(flips);
    if (mismatch(m) < mismatch(l)) l = m;
  }
  const double len = std::max(l[0].length, l[1].length);
  for (int i = 0; i < 4; ++i)  // zero offsets: the two links at a joint meet it at one foot
    if ((l[i].from - l[(i + 3) % 4].to).norm() > tol * std::max(len, scale))
      throw core::InputError(kJoint[i], "joint " + std::to_string(i + 1) + " has a non-zero offset (" +
                                  core::short_number((l[i].from - l[(i + 3) % 4].to).norm()) + "): not a Bennett linkage");
  if (std::abs(l[0].length - l[2].length) > tol * len || std::abs(l[1].length - l[3].length) > tol * len ||
      std::abs(wrap(l[0].twist - l[2].twist)) > tol || std::abs(wrap(l[1].twist - l[3].twist)) > tol)
    throw core::InputError("v", "opposite links differ: not a Bennett linkage");
  RigidTransform base;
  const Vec3 z = g.direction, x = l[3].x;  // x along the ground link H → G
  base.rotation.col(0) = x;
  base.rotation.col(1) = z.cross(x);
  base.rotation.col(2) = z;
  base.translation = l[0].from;
  try {  // the dimensions' refusals blame the second dyad, which has to match the first
    BennettLinkage out = from_parameters(0.5 * (l[0].length + l[2].length), l[0].twist + 0.5 * wrap(l[2].twist - l[0].twist),
                                         0.5 * (l[1].length + l[3].length), l[1].twist + 0.5 * wrap(l[3].twist - l[1].twist),
                                         base, tol);
    out.reference_angle = angle_about(x, l[0].x, z);
    return out;
  } catch (const core::InputError& e) {
    throw core::InputError("v", e.reason);
  }
}

BennettLinkage BennettLinkage::from_tetrahedron(const BennettTetrahedron& t, const RigidTransform& yu_to_world,
                                                double tol) {
  const BennettTetrahedron s = t.second_dyad();
  try {
    return from_dyads(yu_to_world.apply(t.fixed_axis()), yu_to_world.apply(t.moving_axis()),
                      yu_to_world.apply(s.fixed_axis()), yu_to_world.apply(s.moving_axis()), tol);
  } catch (const core::InputError& e) {
    throw core::InputError("t", e.reason);  // the tetrahedron is the argument here
  }
}

double BennettLinkage::angle_ratio() const {
  return std::sin(0.5 * (beta + alpha)) / std::sin(0.5 * (beta - alpha));
}

double BennettLinkage::coupler_angle(double theta1) const {
  // tan(θ2/2) = K cot(θ1/2), as atan2 so that θ1 = 0 (θ2 = ±π) needs no special case
  return 2.0 * std::atan2(std::sin(0.5 * (beta + alpha)) * std::cos(0.5 * theta1),
                          std::sin(0.5 * (beta - alpha)) * std::sin(0.5 * theta1));
}

BennettPose BennettLinkage::at(double theta1) const {
  BennettPose p;
  const double theta2 = coupler_angle(theta1);
  p.joint_angles = {theta1, theta2, -theta1, -theta2};
  const std::array<double, 4> len = {a, b, a, b}, twist = {alpha, beta, alpha, beta};
  RigidTransform f = base;
  for (int i = 0; i < 4; ++i) {
    p.frames[i] = f;
    const Vec3 z = f.rotation.col(2);
    p.axes[i] = Line{z, f.translation.cross(z)};
    p.feet[i] = f.translation;
    f = f * dh_step(p.joint_angles[i], len[i], twist[i]);
  }
  p.coupler = p.frames[2];
  p.loop_residual = std::max((f.rotation - base.rotation).cwiseAbs().maxCoeff(),
                             (f.translation - base.translation).cwiseAbs().maxCoeff() / std::max(a, b));
  return p;
}

}  // namespace screwmesh::geom

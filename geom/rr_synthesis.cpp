#include "screwmesh/geom/rr_synthesis.h"

#include <algorithm>
#include <cmath>

#include "screwmesh/geom/common_normal.h"
#include "screwmesh/geom/dyad_polish.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/geom/three_pose_motion.h"

namespace screwmesh::geom {

namespace {

// Below these a rotation angle (radians) or a slide (relative to the task length) is zero.
constexpr double kMinAngle = 1e-10;
constexpr double kMinSlide = 1e-12;

// The task as the solver sees it, with the words its messages use.
struct Task {
  std::array<RigidTransform, 3> d;        // D12, D13, D23
  std::array<std::string, 3> field;       // the input field to blame for each pair
  std::array<std::string, 3> pair;        // "positions 1 and 2", ...
};

// Refuses (InputError naming the field to blame) two positions that are the same, or that differ
// by a pure translation: the relative screw has no axis.
void refuse_pairs(const Task& task, const std::array<FiniteScrew, 3>& s, double length) {
  for (int k = 0; k < 3; ++k) {
    if (s[k].kind == ScrewKind::identity || (s[k].angle <= kMinAngle && s[k].translation <= kMinSlide * length))
      throw core::InputError(task.field[k], task.pair[k] + " are the same position: three distinct positions are needed");
    if (s[k].kind == ScrewKind::translation || s[k].angle <= kMinAngle)
      throw core::InputError(task.field[k], task.pair[k] + " differ by a pure translation (rotation " +
                                          core::scientific(s[k].angle) + " rad): " +
                                          (k < 2 ? "the relative screw has no axis"
                                                 : "S12 and S13 rotate about parallel axes"));
  }
}

// The Bennett linkage G–W–V–H of the dyads (G, W) and (H, V): its cranks, ground and coupler
// from the common normals of the axes, and how far they are from Bennett's conditions (equal
// opposite links and twists, eq. 2.2: sin ρ / r = sin ξ / p).
BennettDimensions bennett_dimensions(const RRDyad& gw, const RRDyad& hv) {
  const DualNumber crank = common_normal(gw.fixed_axis, gw.moving_axis).angle;
  const DualNumber crank2 = common_normal(hv.fixed_axis, hv.moving_axis).angle;
  const DualNumber ground = common_normal(gw.fixed_axis, hv.fixed_axis).angle;
  const DualNumber coupler = common_normal(gw.moving_axis, hv.moving_axis).angle;
  BennettDimensions b;
  b.r = std::abs(crank.du);
  b.rho = crank.re;
  b.p = std::abs(ground.du);
  b.xi = ground.re;
  b.crank_mismatch = b.r - std::abs(crank2.du);
  b.link_mismatch = b.p - std::abs(coupler.du);
  // opposite twists are equal up to orientation: compare sines and |cosines|
  b.twist_mismatch = std::max(std::abs(std::sin(crank.re) - std::sin(crank2.re)),
                              std::abs(std::sin(ground.re) - std::sin(coupler.re)));
  b.ratio_residual = std::sin(b.rho) / b.r - std::sin(b.xi) / b.p;
  return b;
}

// A finite screw seen in other coordinates (orientation kept, unlike from_transform at θ = π).
FiniteScrew in_frame(const FiniteScrew& s, const RigidTransform& to) {
  const Line l = to.apply(s.axis_line());
  return {l.direction, l.point(), s.angle, s.translation, s.kind};
}

// The axes of d directed like those of ref; a reversed axis turns its angles' signs (polished).
RRDyad oriented_like(RRDyad d, const RRDyad& ref, PolishedDyad* angles = nullptr) {
  if (d.fixed_axis.direction.dot(ref.fixed_axis.direction) < 0.0) {
    d.fixed_axis = d.fixed_axis.reversed();
    if (angles) angles->theta = {-angles->theta[0], -angles->theta[1]};
  }
  if (d.moving_axis.direction.dot(ref.moving_axis.direction) < 0.0) {
    d.moving_axis = d.moving_axis.reversed();
    if (angles) angles->phi = {-angles->phi[0], -angles->phi[1]};
  }
  return d;
}

// The relative screws S12, S13, S23 of the task's displacements and its length: the largest
// slide, or the distance between the points of S12 and S13 (Perez Gracia §4.2.1: with position 1
// as the reference the task is the screws S_1i; docs/conventions.md: D_1i = P_i · P_1⁻¹).
struct RelativeScrews {
  std::array<FiniteScrew, 3> s;
  double length = 0.0;
};

RelativeScrews relative_screws(const Task& task) {
  RelativeScrews r;
  for (int k = 0; k < 3; ++k) r.s[k] = FiniteScrew::from_transform(task.d[k]);
  r.length = std::max({std::abs(r.s[0].translation), std::abs(r.s[1].translation), std::abs(r.s[2].translation),
                       (r.s[0].point - r.s[1].point).norm()});
  return r;
}

// Refuses (InputError naming the field to blame) the tasks that no Bennett linkage reaches:
// equal positions and pure translations (refuse_pairs), parallel S12 and S13 (their 2-system
// holds a pure translation) and a zero slide (the dyads collapse onto the screw axis; docs/conventions.md,
// cases that need care).
void refuse_degenerate_task(const Task& task, const RelativeScrews& r) {
  const std::array<FiniteScrew, 3>& s = r.s;
  refuse_pairs(task, s, r.length);
  const Vec3 n = s[0].axis.cross(s[1].axis);
  if (n.norm() < TwoScrewCylindroid::kMinSinDelta)
    throw core::InputError(task.field[1], "S12 and S13 are parallel (sin δ = " + core::scientific(n.norm()) +
                                        "): their 2-system holds a pure translation and no Bennett linkage reaches the task");
  for (int k = 0; k < 3; ++k)
    if (std::abs(s[k].translation) <= kMinSlide * r.length)
      throw core::InputError(task.field[k], "zero slide between " + task.pair[k] + " (t = " +
                                          core::scientific(s[k].translation) +
                                          ", a pure rotation): the dyads collapse onto its axis");
}

// Refuses a motion that three_pose_motion found degenerate to rounding.
void refuse_degenerate_motion(const Task& task, const ThreePoseMotion& motion) {
  switch (motion.degeneracy) {
    case Degeneracy::none: break;
    case Degeneracy::parallel:
      throw core::InputError(task.field[1], "S12 and S13 are parallel to rounding (" + core::scientific(motion.degeneracy_measure) + ")");
    case Degeneracy::split_conic:
      throw core::InputError(task.field[0], "a relative displacement has zero slide to rounding (" +
                                          core::scientific(motion.degeneracy_measure) + "): the motion conic splits");
    case Degeneracy::double_chord:
      throw core::InputError(task.field[0], "no isolated real solution: the two dyads coincide (eigenvalue gap " +
                                          core::scientific(motion.degeneracy_measure) + ", a nearly planar task)");
  }
}

// The task about the middle o of the common normal of S12 and S13, within d/2 of both axes (so
// that the dual parts carry no large lever arm) even when the feet run off along nearly parallel
// axes: D12, D13 as to_local · D_1i · to_world (translations by ∓o), and the Bennett coupler
// motion through the three poses with its two dyads in closed form (three_pose_motion; Perez
// Gracia §2.5, the RR constraint manifold of eqs. 2.6-2.12).
struct LocalMotion {
  RigidTransform to_world;
  std::array<RigidTransform, 2> d;
  ThreePoseMotion motion;
};

LocalMotion local_motion(const Task& task, const TwoScrewCylindroid& cylindroid) {
  const Vec3 o = 0.5 * (cylindroid.foot_a + cylindroid.foot_b);
  const RigidTransform to_local{Mat3::Identity(), -o}, to_world{Mat3::Identity(), o};
  const std::array<RigidTransform, 2> local = {to_local * task.d[0] * to_world,
                                               to_local * task.d[1] * to_world};
  const ThreePoseMotion motion = three_pose_motion(DualQuaternion::from_transform(local[0]),
                                                   DualQuaternion::from_transform(local[1]));
  refuse_degenerate_motion(task, motion);
  return {to_world, local, motion};
}

// The principal frame of the cylindroid of S12 and S13 (principal → world), its inverse, and the
// two screws placed in it as the design equations see them (Modified Yu's coordinates coincide
// with the principal axes, §4.6).
struct PrincipalView {
  RigidTransform frame, inverse;
  std::array<PrincipalScrewPlace, 2> places;
};

PrincipalView principal_view(const TwoScrewCylindroid& cylindroid, const std::array<FiniteScrew, 3>& s) {
  const RigidTransform to_principal = cylindroid.principal_frame.inverse();
  return {cylindroid.principal_frame, to_principal,
          {PrincipalScrewPlace::from_screw(in_frame(s[0], to_principal)),
           PrincipalScrewPlace::from_screw(in_frame(s[1], to_principal))}};
}

// One dyad of the motion as the synthesis reports it. The closed form, its angles, then Newton on
// the reaching equations D_1i = Rot_G(θ_i) · Rot_W(φ_i) (docs/conventions.md; Perez Gracia eq. 2.8) for the
// last digits when the closed form has not got them (polish_dyad keeps a start it cannot improve);
// then the dyad in the world and principal frames, its Modified Yu coordinates (a, b, c, κ)
// (§4.6, eqs. 4.18-4.19) with both axes directed like theirs, and the residuals of the design
// equations at them (eqs. 4.20-4.22, the cross-check). polished: the angles, their signs
// following the world axes.
SynthesizedDyad synthesized_dyad(const RRDyad& closed, const LocalMotion& local, double length,
                                 const PrincipalView& principal_view, PolishedDyad& polished) {
  SynthesizedDyad dy;
  const DyadReach r2 = reach(closed, local.d[0]), r3 = reach(closed, local.d[1]);
  polished = polish_dyad(closed, {r2.theta, r3.theta}, {r2.phi, r3.phi}, local.d, length);
  const RRDyad world = polished.dyad.transformed(local.to_world);
  const RRDyad principal = world.transformed(principal_view.inverse);
  dy.yu = ModifiedYu::from_dyad(principal, &dy.yu_fit);
  const RRDyad canonical = dy.yu.dyad();
  dy.principal = oriented_like(principal, canonical);
  dy.world = oriented_like(world, canonical.transformed(principal_view.frame), &polished);
  dy.design = design_residuals(dy.yu, principal_view.places);
  return dy;
}

// The proof, in the world frame and from the input displacements d1i = (I, D12, D13): the
// residual of reaching each position with each dyad at its angles, absolute and with
// translations relative to out.scale. Position 1 is the dyad's reference: θ = φ = 0 exactly.
void prove_reach(const std::array<RigidTransform, 3>& d1i, const std::array<PolishedDyad, 2>& polished,
                 RRSynthesis& out) {
  for (int k = 0; k < 2; ++k) {
    SynthesizedDyad& dy = out.dyads[k];
    dy.reach[0] = DyadReach{};
    for (int i = 1; i < 3; ++i) {
      DyadReach& x = dy.reach[i];
      x.theta = std::remainder(polished[k].theta[i - 1], 2.0 * M_PI);
      x.phi = std::remainder(polished[k].phi[i - 1], 2.0 * M_PI);
      const RigidTransform m = dy.world.displacement(x.theta, x.phi);  // once: both measures use it
      x.residual = reach_gap(m, d1i[i], 1.0);
      out.max_residual = std::max(out.max_residual, x.residual);
      out.relative_residual = std::max(out.relative_residual, reach_gap(m, d1i[i], out.scale));
    }
  }
}

// The synthesis (Perez Gracia §5.2, the design procedure): the relative screws, their cylindroid
// and its principal frame (§5.2.1, eqs. 3.13 and 3.20; Parkin's pitch, docs/conventions.md), the two dyads,
// the Bennett linkage they form (eq. 2.2) and the proof.
RRSynthesis solve(const Task& task) {
  RRSynthesis out;
  const RelativeScrews r = relative_screws(task);
  refuse_degenerate_task(task, r);
  const std::array<FiniteScrew, 3>& s = r.s;
  out.relative_screws = {s[0], s[1]};
  out.cylindroid = TwoScrewCylindroid::from_screws({s[0].axis_line(), s[0].parkin_pitch()},
                                                   {s[1].axis_line(), s[1].parkin_pitch()});
  out.scale = std::max({r.length, task.d[0].translation.norm(), task.d[1].translation.norm()});
  if (!(out.scale > 0.0)) out.scale = 1.0;
  const LocalMotion local = local_motion(task, out.cylindroid);
  const PrincipalView principal = principal_view(out.cylindroid, s);
  std::array<PolishedDyad, 2> polished;
  for (int k = 0; k < 2; ++k)
    out.dyads[k] = synthesized_dyad(local.motion.dyads[k], local, r.length, principal, polished[k]);
  // A deterministic order: the dyad whose moving vertex is above its fixed vertex (c > 0) first.
  if (out.dyads[0].yu.c < out.dyads[1].yu.c) {
    std::swap(out.dyads[0], out.dyads[1]);
    std::swap(polished[0], polished[1]);
  }
  out.bennett = bennett_dimensions(out.dyads[0].world, out.dyads[1].world);
  // The scale of residuals: the task's lengths, the linkage's, and the size of the input numbers.
  out.scale = std::max({out.scale, out.bennett.r, out.bennett.p});
  prove_reach({RigidTransform::identity(), task.d[0], task.d[1]}, polished, out);
  return out;
}

}  // namespace

RRSynthesis synthesize_rr(const std::array<RigidTransform, 3>& p) {
  auto f = [](int i) { return core::element("positions", std::size_t(i)); };
  const RigidTransform p1inv = p[0].inverse();
  Task task{{p[1] * p1inv, p[2] * p1inv, p[2] * p[1].inverse()},
            {f(1), f(2), f(2)},
            {"positions 1 and 2", "positions 1 and 3", "positions 2 and 3"}};
  return solve(task);
}

RRSynthesis synthesize_rr(const FiniteScrew& s12, const FiniteScrew& s13) {
  const RigidTransform d12 = s12.to_transform(), d13 = s13.to_transform();
  Task task{{d12, d13, d13 * d12.inverse()},
            {"s12", "s13", "s13"},
            {"positions 1 and 2", "positions 1 and 3", "positions 2 and 3"}};
  return solve(task);
}

}  // namespace screwmesh::geom

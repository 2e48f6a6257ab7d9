#pragma once
// BennettLinkage: the movable spatial 4R loop (Perez Gracia ch. 2). Joints J1..J4 in loop order
// G (fixed), W (moving, on the crank), V (moving, on the coupler side of the output link), H (fixed);
// links 1 = G–W and 3 = V–H have length a and twist α, links 2 = W–V (the coupler) and 4 = H–G (the
// ground) have length b and twist β, with Bennett's condition sin α / a = sin β / b (eq. 2.2).
// Denavit-Hartenberg form with zero offsets: F_i = F_{i−1} Rz(θ_i) Tx(a_i) Rx(α_i), F_0 = base,
// F_4 = F_0 (loop closure); the twist α_i is the signed angle from J_i to J_{i+1} about the link
// direction x_i (from J_i's foot to J_{i+1}'s foot). Angles in radians, lengths in the input's unit.
#include <array>
#include <string>

#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::geom {

struct BennettTetrahedron;

// One closed configuration of the linkage, world coordinates.
struct BennettPose {
  std::array<double, 4> joint_angles{};  // θ1 (input, at G), θ2 (at W), θ3 = −θ1 (at V), θ4 = −θ2 (at H)
  std::array<RigidTransform, 4> frames;  // F_0..F_3: frame i has z along J_{i+1}, origin at its foot
  std::array<Line, 4> axes;              // J1..J4 = G, W, V, H
  std::array<Vec3, 4> feet;              // the joint feet: where links i−1 and i meet J_i
  RigidTransform coupler;                // F_2: a frame fixed on the coupler (link W–V), in the world
  double loop_residual = 0.0;            // |F_3 Rz(θ4) Tx(b) Rx(β) − F_0|, max entry, lengths / max(a, b)
};

struct BennettLinkage {
  double a = 1.0;       // length of links 1 (G–W) and 3 (V–H), > 0
  double alpha = 0.5;   // their twist α, radians
  double b = 1.0;       // length of links 2 (W–V) and 4 (H–G), > 0
  double beta = 1.0;    // their twist β, radians
  RigidTransform base;  // F_0: z along G, x along the ground link (H's foot → G's foot), origin on G
  double reference_angle = 0.0;  // the input angle θ1 of the position the linkage was built in

  // Relative tolerance on Bennett's condition, |b sin α − a sin β| ≤ tol · max(a, b).
  static constexpr double kDefaultTolerance = 1e-9;

  // From link lengths and twists; refuses (InputError naming the argument: a, alpha, b or beta)
  // non-finite or non-positive lengths, twists ≡ 0 mod π (a planar or spherical 4R, not a Bennett linkage), α = β (then a = b
  // and the loop is folded: V lies on G), and a violation of eq. (2.2) beyond tol.
  static BennettLinkage from_parameters(double a, double alpha, double b, double beta,
                                        const RigidTransform& base = RigidTransform::identity(),
                                        double tol = kDefaultTolerance);
  // From two RR dyads at position 1: fixed G with moving W, fixed H with moving V (world lines).
  // The senses of V and H are adopted so that opposite twists agree; refuses consecutive axes that
  // are parallel or meet, non-zero joint offsets, unequal opposite links or twists and a violation
  // of eq. (2.2), each beyond tol (relative to the largest length). InputError names the joint
  // argument (g, w, h or v) to blame.
  static BennettLinkage from_dyads(const Line& g, const Line& w, const Line& h, const Line& v,
                                   double tol = kDefaultTolerance);
  // From the Bennett tetrahedron in Modified Yu's coordinates (a, b, c, κ): G, W by eqs. (4.18)-
  // (4.19), H, V by the second dyad (b, a, −c, 2π − κ); yu_to_world places the tetrahedron.
  static BennettLinkage from_tetrahedron(const BennettTetrahedron& t,
                                         const RigidTransform& yu_to_world = RigidTransform::identity(),
                                         double tol = kDefaultTolerance);

  // sin((β+α)/2) / sin((β−α)/2): tan(θ1/2) tan(θ2/2) = K (docs/conventions.md, misprint 6, eqs. 2.4-2.5).
  double angle_ratio() const;
  // θ2 for the input θ1 (radians), from the angle relation; continuous through θ1 = 0.
  double coupler_angle(double theta1) const;
  // The closed chain at input angle θ1 (radians). The spatial Bennett loop has one assembly for
  // each input angle: the angle condition's other root does not close (tested).
  BennettPose at(double theta1) const;
};

}  // namespace screwmesh::geom

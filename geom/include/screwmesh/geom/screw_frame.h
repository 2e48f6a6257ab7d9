#pragma once
// SCREWFRAME of Perez Gracia appendix 1: the frame {V, N, S} of a line L seen from a reference
// line S, in which L = cos θ̂ S + sin θ̂ V.
#include "screwmesh/geom/common_normal.h"
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::geom {

struct ScrewFrame {
  Vec3 origin = Vec3::Zero();  // the foot of the common normal on S (length unit)
  Line v;                      // V = N × S, through origin
  Line n;                      // N: the common normal of S and L, directed by s × l (as common_normal)
  Line s;                      // S: the reference line itself
  DualNumber angle;            // θ̂ = θ + ε d from S to L about N (common_normal(S, L).angle)

  // The frame as a transform from frame coordinates (x along V, y along N, z along S, origin at
  // the foot on S) to world coordinates; right-handed since V × N = S.
  RigidTransform to_world() const;
};

// The frame of line l seen from the reference line s. As dual vectors (unit lines),
// l̂ = cos θ̂ ŝ + sin θ̂ v̂. The Maple procedure stores each frame line as (direction, foot point);
// here they are proper lines (unit direction, moment). For parallel lines N follows common_normal.
ScrewFrame screw_frame(const Line& s, const Line& l, double parallel_tol = 1e-10);

}  // namespace screwmesh::geom

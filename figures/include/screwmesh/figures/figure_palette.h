#pragma once
// FigurePalette: the colours of the figures and of the run's exported parts, declared once.
#include <array>

#include "screwmesh/geom/vec.h"

namespace screwmesh::figures {

using geom::Vec3;

// The colours (linear RGB in [0, 1]) of every preset, one per kind of thing drawn. The run's
// exported parts take theirs from here too, so that a file and a figure show a part alike.
struct FigurePalette {
  Vec3 surface = Vec3(0.80, 0.56, 0.28);      // cylindroids
  Vec3 tetrahedron = Vec3(0.55, 0.70, 0.45);  // the Bennett tetrahedron (solid and frame)
  Vec3 generator = Vec3(0.25, 0.17, 0.08);    // generators drawn on a surface
  Vec3 nodal_line = Vec3(0.05, 0.05, 0.05);
  Vec3 axis_max = Vec3(0.75, 0.08, 0.06);     // principal axis of the largest pitch
  Vec3 axis_min = Vec3(0.06, 0.22, 0.70);     // principal axis of the smallest pitch
  Vec3 screw_a = Vec3(0.10, 0.50, 0.20);      // generating screws S_A (S12) and S_B (S13)
  Vec3 screw_b = Vec3(0.55, 0.15, 0.60);
  Vec3 dyad_1 = Vec3(0.15, 0.15, 0.15);       // joint axes of the dyad G–W
  Vec3 dyad_2 = Vec3(0.08, 0.30, 0.36);       // joint axes of the dyad H–V
  Vec3 link_line = Vec3(0.40, 0.40, 0.42);    // common normals of consecutive joints (the links)
  // The link solids link-1 … link-4 of a Bennett linkage, one colour each so that they read apart.
  std::array<Vec3, 4> links = {Vec3(0.75, 0.20, 0.15), Vec3(0.20, 0.45, 0.75), Vec3(0.85, 0.65, 0.20),
                               Vec3(0.35, 0.35, 0.38)};
  Vec3 strings = Vec3(0.35, 0.45, 0.60);      // the string model of a cylindroid (its rods)
};

}  // namespace screwmesh::figures

#pragma once
// The papers' lost figures as Figure presets. The geometry comes from geom; the surfaces are
// TriangleMesh values the caller builds (the mesh module tessellates them — raytrace does not
// link CGAL); the presets add the lines the papers draw and choose view and colours.
#include <cmath>

#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/raytrace/figure.h"

namespace screwmesh::raytrace {

// The colours of every preset (linear RGB): one per kind of thing drawn. The run's exported parts
// take theirs from here too, so that a file and a figure show a part alike.
struct FigurePalette {
  Vec3 surface = Vec3(0.80, 0.56, 0.28);      // cylindroids
  Vec3 tetrahedron = Vec3(0.55, 0.70, 0.45);  // the Bennett tetrahedron
  Vec3 generator = Vec3(0.25, 0.17, 0.08);    // generators drawn on a surface
  Vec3 nodal_line = Vec3(0.05, 0.05, 0.05);
  Vec3 axis_max = Vec3(0.75, 0.08, 0.06);     // principal axis of the largest pitch
  Vec3 axis_min = Vec3(0.06, 0.22, 0.70);     // principal axis of the smallest pitch
  Vec3 screw_a = Vec3(0.10, 0.50, 0.20);      // generating screws S_A (S12) and S_B (S13)
  Vec3 screw_b = Vec3(0.55, 0.15, 0.60);
  Vec3 dyad_1 = Vec3(0.15, 0.15, 0.15);       // joint axes of the dyad G–W
  Vec3 dyad_2 = Vec3(0.08, 0.30, 0.36);       // joint axes of the dyad H–V
  Vec3 link_line = Vec3(0.40, 0.40, 0.42);    // common normals of consecutive joints (the links)
};

// The classical view of a cylindroid: its nodal line upright, seen from between its principal
// axes (35° from axis_first toward axis_second) and elevation_deg above the plane they span.
View cylindroid_view(const Vec3& nodal, const Vec3& axis_first, const Vec3& axis_second,
                     double elevation_deg = 20.0);

// Ramahi-Tokad Example 1: g1 = (0, 0.86602, 0.5), v1 = (8, 1.73205, 1), g2 = (0, −0.86602, 0.5),
// v2 = (−8, −3.4641, 2), so that d = 8, h = 2 and β = π/3 (eq. 35).
geom::FiniteScrewCylindroid ramahi_tokad_example1();

// The parameter ranges of Ramahi-Tokad Figure 2: (π − 0.001) ≥ α ≥ (−π + 0.001), 6 ≥ t ≥ −6.
struct FscRanges {
  double alpha0 = -M_PI + 0.001, alpha1 = M_PI - 0.001;
  double t0 = -6.0, t1 = 6.0;
};

// Ramahi-Tokad Figure 2: the plot of FSC(α, t) = ζ⊥1α + t n1α (eq. 38) — `surface` is the
// caller's mesh of it over `ranges` (empty: generators only) — with `generators` generators at
// equal steps of α drawn on it, the nodal line between the surface's ends (eqs. 21-22) and the
// two principal axes (the central generators).
Figure ramahi_tokad_figure2(const geom::FiniteScrewCylindroid& c, core::TriangleMesh surface,
                            const FscRanges& ranges = {}, int generators = 16,
                            const FigurePalette& palette = {});

}  // namespace screwmesh::raytrace

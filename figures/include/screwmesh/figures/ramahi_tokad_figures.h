#pragma once
// Ramahi and Tokad's paper as figure data: its Example 1 and its lost Figure 2 as a preset.
// The geometry comes from geom; the surface is a TriangleMesh the caller builds (the mesh
// module tessellates it — figures does not link CGAL); the preset adds the lines the paper
// draws and chooses view and colours.
#include <cmath>

#include "screwmesh/core/triangle_mesh.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/geom/finite_screw_cylindroid.h"
#include "screwmesh/raytrace/figure.h"

namespace screwmesh::figures {

// Ramahi-Tokad Example 1: g1 = (0, 0.86602, 0.5), v1 = (8, 1.73205, 1), g2 = (0, −0.86602, 0.5),
// v2 = (−8, −3.4641, 2), so that d = 8, h = 2 and β = π/3 (eq. 35).
geom::FiniteScrewCylindroid ramahi_tokad_example1();

// The parameter ranges of Ramahi-Tokad Figure 2: (π − 0.001) ≥ α ≥ (−π + 0.001), 6 ≥ t ≥ −6.
struct FscRanges {
  double alpha0 = -M_PI + 0.001, alpha1 = M_PI - 0.001;  // radians
  double t0 = -6.0, t1 = 6.0;                            // length along the generators
};

// Ramahi-Tokad Figure 2: the plot of FSC(α, t) = ζ⊥1α + t n1α (eq. 38) — `surface` is the
// caller's mesh of it over `ranges` (empty: generators only) — with `generators` generators at
// equal steps of α drawn on it, the nodal line between the surface's ends (eqs. 21-22) and the
// two principal axes (the central generators).
raytrace::Figure ramahi_tokad_figure2(const geom::FiniteScrewCylindroid& c, core::TriangleMesh surface,
                                      const FscRanges& ranges = {}, int generators = 16,
                                      const FigurePalette& palette = {});

}  // namespace screwmesh::figures

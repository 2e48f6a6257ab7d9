#pragma once
// overhanging_edges: the edges of a solid along which an FDM printer lays a layer's outline out on
// air by more than a 45° overhang, though neither face of the edge faces down that steeply.
//
// Why. A facet steeper than 45° is an overhang (print_analysis.h), but two facets that each face
// down at 45° or less can meet in a convex ridge, such as a keel's bottom edge, that descends less
// steeply than either: as the layers rise, the outline's corner at the ridge moves along it, cot ε
// per unit of height (ε the ridge's elevation), so at ε < 45° each layer's corner lies more than
// one layer height beyond the layer below, the extrusion hangs in air there, and a slicer that
// compares each layer with the one below (PrusaSlicer's auto supports) builds support under it.
//
// The test, per edge shared by two facets with unit outward normals n1, n2: at the edge's height
// the part's cross-section is locally a wedge with its apex on the edge, bounded by the traces of
// the two facets (the intersection of their half-planes where the edge is convex, their union
// where it is concave). One unit of height up, the apex has moved by v, the horizontal part of
// the edge's direction scaled to unit rise, and the wedge with it; the farthest point of the new
// wedge from the old is its apex, at distance dist(v, wedge). The edge overhangs when that exceeds
// tan(overhang_deg) (1 at 45°, what a facet at the limit advances). A level edge does not move
// with the layers: a level ridge facing down starts its layer on air along a line, which prints
// as a bridge where its ends are anchored (a diamond pin's lower corner) and is an island where
// they are not (layer_islands.h finds it), so it is not counted here; nor are edges with both ends
// on the bed, edges of a level facet (bed contact or overhang area already) or concave edges.
#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

// The total length (mm) of the overhanging edges of `part` (a closed, consistently oriented mesh;
// edges not shared by exactly two triangles are skipped), for the bed at z = bed_z (mm; an end
// within kBedTolerance of it is on the bed) and the overhang limit overhang_deg (degrees from
// vertical, in (0, 90)). Cost: O(triangles log triangles).
double overhanging_edge_length(const core::TriangleMesh& part, double bed_z, double overhang_deg = 45.0);

}  // namespace screwmesh::mesh

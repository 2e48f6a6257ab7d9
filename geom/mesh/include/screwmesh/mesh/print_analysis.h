#pragma once
// print_analysis: what an FDM printer makes of a set of solids printed together as they stand:
// which downward surfaces need support, which would fuse or sag onto another part, which parts
// start a layer in mid air, and how close the parts come to each other.
//
// Frame. Millimetres, +Z is the build direction, and the bed is the plane z = bed, the lowest
// point of the whole input (every part, not each part's own).
//
// Parts. The pieces printed together. From one mesh: its connected components (triangles sharing
// a vertex index), except that a shell enclosing negative volume (a cavity, its normals pointing
// into the void) belongs to the smallest positive shell whose bounding box contains its own; any
// other nested shell (a ball in a hollow sphere) is a part of its own. From a list of meshes: one
// part per mesh, as given.
//
// Facets, classified by their unit outward normal n and area (mm²):
// - bed contact: every corner within kBedTolerance (0.01 mm) of the bed and n_z < −0.999;
// - overhang: n_z < −sin(overhang_deg) − 1e-6 (the surface leans more than overhang_deg from
//   vertical; exactly-45° facets are printable at the default), unless bed contact;
// - anything else is printable on its own and is not counted.
// An overhang facet is split into n² sub-triangles of equal area by its barycentric grid, n =
// ⌈longest edge / kSampleSpacing⌉ rounded up to even (1 for a facet no longer than the spacing,
// at most kMaxSubdivisions), so that lines through the grid's nodes, such as an edge of another
// part under a box face's midline, split the area exactly. From each sub-triangle's centroid a ray
// goes straight down (−Z); the nearest surface of ANOTHER part it meets (a triangle facing up:
// from outside a solid, a ray going down meets it there first), at vertical distance d, files
// the sub-triangle's area under
// - fused_mm2: d < fuse_gap (0.4 mm: the first two 0.2 mm layers over another part bond to it);
// - sag_mm2: fuse_gap ≤ d < sag_gap (1 mm: it sags onto that part, and no support fits);
// - overhang_over_part_mm2: d ≥ sag_gap (support would have to stand on that part);
// - overhang_over_bed_mm2: no other part below (support from the bed).
// The part's own surfaces below are ignored: support that would rest on the part itself is
// counted as over the bed, the class of support a slicer builds anyway.
//
// Floating islands, layer by layer. Slice k is the plane z = bed + (k + 0.5)·layer_height, k ≥ 0.
// Each part's cross-section in a slice is rasterised on a grid of `pixel` cells over the part's
// XY bounding box (a cell is in when its centre is inside by the even-odd rule over the slice's
// segments; a vertex on the plane counts as above it), and split into regions: cells at most two
// apart (touching at a side or a corner, or with one empty cell between) are one region, so that
// the thin sliver where a slanted surface starts is one island, not as many as its cells. A
// region of slice k ≥ 1 that does not overlap the part's own cross-section of slice k − 1,
// dilated by one cell (its 8 neighbours), is an island start: it rests on nothing of its part
// (another part below does not hold it up). Regions of slice 0 rest on the bed. A grid is never
// more than kMaxRasterCells (layer_islands.h) cells a side, nor a part more than kMaxSlices
// slices tall: a larger part gets coarser cells or layers. Features narrower than a cell may be
// missed, and a region over a missed one counted as an island.
//
// Least gap (mm): the least distance from a vertex of one part to the triangles of another, over
// every ordered pair of parts (AABB tree closest-point queries); an edge passing closer to an edge
// than any vertex does is missed, which is good enough for parts whose facets are small beside
// their distance. Infinite with one part.
//
// Verdict of the input, by the overhang classification alone (the least gap does not enter it):
// "fused" when a part's fused_mm2 + sag_mm2 exceeds kAreaThreshold (0.01 mm²); otherwise "needs
// support" when a part's overhang_over_bed_mm2 + overhang_over_part_mm2 exceeds kAreaThreshold,
// its overhanging_edges_mm exceeds kEdgeThreshold, or a part has a floating island; otherwise "free".
//
// Command line: `screwmesh check --print FILE...` adds to each file's entry "print": {"verdict":
// "free" | "needs support" | "fused", "parts": [{"bed_contact_mm2", "overhang_over_bed_mm2",
// "overhang_over_part_mm2", "fused_mm2", "sag_mm2", "floating_islands", "overhanging_edges_mm"}], "min_gap_mm": number or
// null with one part}, the parts being the file's components as above ("print": null for a mesh
// with an index out of range or a coordinate not finite); check's exit code does not depend on it.
//
// Cost (one core, screwmesh_bench --benchmark_filter=PrintAnalysis, median of 5): the island
// sweep, O(the triangles crossing each slice and the raster rows their segments span), 22 ms for
// a 50k-triangle torus standing 60 mm tall; with several parts also an AABB tree of the triangles
// facing up and a ray per overhang sub-triangle, and a closest-point query per vertex of each
// other part near enough to matter, whose cost grows with the gap searched: 17 ms for the
// clearance coupon, 260 ms for two linked 25k-triangle tori 10 mm apart (170k rays: 30 ms; the
// least gap: 200 ms).
#include <limits>
#include <string_view>
#include <vector>

#include "screwmesh/core/triangle_mesh.h"

namespace screwmesh::mesh {

inline constexpr double kBedTolerance = 0.01;     // mm: a corner this close to the bed is on it
inline constexpr double kSampleSpacing = 0.25;    // mm: an overhang sub-triangle's longest edge, at most
inline constexpr int kMaxSubdivisions = 64;       // …but a facet is split into no more than 64² of them
inline constexpr double kAreaThreshold = 0.01;    // mm²: less than this of a class is no finding
inline constexpr double kEdgeThreshold = 0.1;     // mm: less than this of overhanging edges is no finding

// Lengths in mm, angles in degrees.
struct PrintAnalysisOptions {
  double layer_height = 0.2;   // > 0: the slices of the island test
  double pixel = 0.1;          // > 0: the cell of a slice's raster
  double overhang_deg = 45.0;  // in (0, 90): facing down, a surface leaning more than this from vertical needs support
  double fuse_gap = 0.4;       // ≥ 0: below this distance a surface over another part fuses with it
  double sag_gap = 1.0;        // ≥ fuse_gap: below this it sags onto the part
};

// One part's findings (areas in mm², lengths in mm).
struct PartPrintability {
  double bed_contact_mm2 = 0.0;
  double overhang_over_bed_mm2 = 0.0;
  double overhang_over_part_mm2 = 0.0;  // ≥ sag_gap above another part
  double fused_mm2 = 0.0;               // < fuse_gap above another part
  double sag_mm2 = 0.0;                 // fuse_gap … sag_gap above another part
  int floating_islands = 0;
  // The length of the edges that lay a layer's outline out on air beyond a 45° step although
  // neither facet of the edge is an overhang (overhanging_edges.h): a keel's ridge rising less
  // steeply than 45°, a keel's tip.
  double overhanging_edges_mm = 0.0;
  // The bottom of the layer whose slice first shows the lowest island (bed + k·layer_height, at
  // most one layer below the island's lowest point); infinite without an island.
  double lowest_island_z = std::numeric_limits<double>::infinity();
  double lowest_z = 0.0;  // the part's lowest point (0 for a part with no triangle)
  double height = 0.0;    // its extent along Z
};

enum class PrintVerdict { free, needs_support, fused };

struct PrintAnalysis {
  std::vector<PartPrintability> parts;  // in the order of the parts (of first triangles, for one mesh)
  double min_gap_mm = std::numeric_limits<double>::infinity();
  PrintVerdict verdict = PrintVerdict::free;
};

// The analysis of mesh's parts (its components; see above). Throws core::InputError naming
// "mesh" (an index out of range, a coordinate not finite) or the option (e.g. "layer_height").
PrintAnalysis analyze_print(const core::TriangleMesh& mesh, const PrintAnalysisOptions& options = {});

// The analysis of parts, one part per mesh (each may hold several shells); InputError names
// "parts[k]" for a bad mesh.
PrintAnalysis analyze_print(const std::vector<core::TriangleMesh>& parts, const PrintAnalysisOptions& options = {});

// "free", "needs support", "fused": the contract's spelling.
std::string_view verdict_name(PrintVerdict verdict);

}  // namespace screwmesh::mesh

#pragma once
// RunSpec: the job spec of `screwmesh run` (docs/spec.md): which geometry, which solids, which
// export formats and which figures. Every choice has a default; unknown keys are errors.
#include <cmath>
#include <string>
#include <vector>

#include "json_io.h"

namespace screwmesh::cli {

// One figure to render.
struct FigureSpec {
  std::string name;                 // output file stem, figures/NAME.png
  std::string preset;               // what to draw (see docs/spec.md)
  std::string view;                 // isometric | front | top | side; empty: the preset's own view
  int width = 1920, height = 1080;  // pixels
  int samples = 4;                  // samples per pixel
  bool transparent = false;         // RGBA with alpha 0 where nothing is
  int frames = 0;                   // > 0: an image sequence of the preset's motion, NAME-0000.png …
};

struct RunSpec {
  std::string description;
  std::string task_kind;            // positions | relative_screws | line_displacement | screws | bennett
  json task;                        // the task object, read by the geometry stage
  std::vector<std::string> solids;  // cylindroid, cylindroid-strings, tetrahedron, tetrahedron-frame, links, assembly
  std::vector<std::string> formats; // stl, stl-ascii, obj, ply, glb, 3mf
  std::vector<FigureSpec> figures;
  double scale_mm = 0.0;            // millimetres per input length unit; 0: sized from the geometry
  double thickness_mm = 1.2;        // wall of the printable cylindroid solid
  double clearance_mm = 0.3;        // radial joint clearance of the link parts
  double chordal_error_mm = 0.05;   // tessellation tolerance
  double assembly_angle_deg = NAN;  // input angle θ of the assembly pose; NaN: the middle of the
                                    // widest collision-free range
};

// The task kinds, and the solids each can make.
const std::vector<std::string>& task_kinds();
std::vector<std::string> default_solids(const std::string& task_kind);

// Parses and validates a spec (errors name the JSON path, unknown keys get a did-you-mean).
RunSpec parse_run_spec(const json& j);

}  // namespace screwmesh::cli

#pragma once
// The page fields of a spec's figure (docs/spec.md "figures"): the file format, a size in
// millimetres at a dpi, and whether labels and legend are drawn.
#include <nlohmann/json.hpp>

#include <string>

#include "screwmesh/pipeline/job.h"

namespace screwmesh::spec {

// Reads the page fields of figure `j` (at spec path `path`) into f: "format" (png, pdf, svg),
// "dpi" (pixels an inch, [36, 2400]), "size_mm" ([width, height] in millimetres, which sets the
// size in pixels at that dpi; not together with "width" or "height"), "labels", "legend"
// (true / false), "font_pt" (label size in points, [3, 36]) and "opacity" ({part name: (0, 1]},
// over the preset's own). InputError naming the field.
void read_figure_page(const nlohmann::json& j, const std::string& path, pipeline::FigureRequest& f);

}  // namespace screwmesh::spec

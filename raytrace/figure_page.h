#pragma once
// Internal: a figure as a PDF or SVG page — the rendered picture embedded as an image at its
// pixel size (width / dpi by height / dpi inches) and the annotation layout drawn over it as
// vectors (paths and text with embedded fonts), through Cairo's PDF and SVG surfaces.
#include <filesystem>

#include "screwmesh/raytrace/annotation.h"
#include "screwmesh/raytrace/figure.h"
#include "screwmesh/raytrace/image.h"

namespace screwmesh::raytrace {

// Writes the page atomically to path; format is pdf or svg. Throws core::OutputError naming
// the path when it cannot be written.
void write_page(const Image& picture, const AnnotationLayout& layout, double dpi,
                FigureFormat format, const std::filesystem::path& path);

}  // namespace screwmesh::raytrace

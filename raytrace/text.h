#pragma once
// Internal: text through Pango and Cairo, set the same way on every surface (image, PDF, SVG) —
// no hinting, unrounded glyph positions, grey antialiasing — so that a label measures the same
// wherever it is drawn and a PNG's text is the same bytes on every run.
#include <cairo.h>

#include <string>

#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

// A font: fontconfig family list ("CMU Serif, DejaVu Serif") and size in user units (pixels).
struct TextStyle {
  std::string font;
  double size = 16;
  bool bold = false;
};

// The logical extent of `markup` (Pango markup) set in `style`: width, height in user units.
struct TextExtent {
  double width = 0, height = 0;
};
TextExtent measure_text(const std::string& markup, const TextStyle& style);

// Draws `markup` with its logical box's top left at (x, y) in `color` (sRGB, 0…1), over a halo
// of `halo` user units of white (none when 0) that keeps it readable on any background.
void draw_text(cairo_t* cr, const std::string& markup, const TextStyle& style, double x, double y,
               const geom::Vec3& color, double halo);

// sRGB (0…1) of a linear RGB colour, as Cairo draws it.
geom::Vec3 to_srgb(const geom::Vec3& linear);

}  // namespace screwmesh::raytrace

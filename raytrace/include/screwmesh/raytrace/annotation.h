#pragma once
// Annotation: what a figure says in words — a label beside each named line or point, a legend
// that maps colours to names — and where the labels go: placed next to their objects, inside
// the image, clear of one another and of the legend (layout_annotations). The text is drawn
// with Pango and Cairo (raytrace/text.cpp) in the same layout on the PNG, PDF and SVG.
#include <string>
#include <vector>

#include "screwmesh/geom/vec.h"

namespace screwmesh::raytrace {

using geom::Vec3;

class Camera;
struct Figure;

// A named point of a figure (a joint, an end Y1 of the nodal line): labelled where it projects.
struct Mark {
  Vec3 position;                           // world units
  std::string label;                       // Pango markup, e.g. "Y<sub>1</sub>"
  Vec3 color = Vec3(0.1, 0.1, 0.1);        // linear RGB of the label text and its dot
};

// One row of the legend: a colour swatch and its name.
struct LegendEntry {
  enum class Swatch { line, surface };
  std::string text;                        // Pango markup
  Vec3 color;                              // linear RGB, as the object is coloured
  Swatch swatch = Swatch::line;
};

// The figure's text, and the resolution it is set at.
struct FigureText {
  bool labels = true;                      // the labels of named lines and marks
  bool legend = true;                      // the legend, when the figure has entries
  double font_pt = 8.0;                    // label size in points; the legend's is 0.8 of it
  // Pixels an inch: the point size in pixels (font_pt · dpi / 72) and, for PDF and SVG, the
  // page size (width / dpi inches). Fonts: fontconfig's first of these families it has.
  double dpi = 192.0;
  std::string font = "CMU Serif, DejaVu Serif";
};

// An axis-aligned box in pixels of the image (x right, y down from the top left).
struct PixelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(double w, double h) const { return x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h; }
};

// A label where layout_annotations put it: its box (text and halo), the point of its object it
// names (anchor, pixels) and whether a leader line joins them (the box stands off the anchor).
struct PlacedLabel {
  std::string text;
  Vec3 color;
  PixelBox box;
  double anchor_x = 0, anchor_y = 0;
  bool leader = false;
  bool mark = false;                       // a Mark's label: a dot is drawn at the anchor
  int line = -1;                           // index in Figure::lines, or −1 for a mark
};

// Every label placed, the legend's box, and the labels no free place was found for.
struct AnnotationLayout {
  double width = 0, height = 0;            // the image, pixels
  double font_px = 0;                      // label size in pixels
  double legend_px = 0;                    // legend text size in pixels (0.8 of the labels')
  std::vector<PlacedLabel> labels;
  std::vector<LegendEntry> legend;         // as drawn, in order
  PixelBox legend_box;                     // empty (zero size) without a legend
  double legend_cover = 0;                 // the fraction of legend_box the drawing covers
  std::vector<std::string> unplaced;
  std::string font;
};

// Where the figure's labels and legend go in its image through `camera`: the legend in the
// corner that covers least of the drawing, then each label (lines in order, then marks) at the
// free place nearest its object that covers least of the drawing and crosses no other label.
// The drawing's footprint is the geometry projected by screwmesh (not the rendered pixels), so
// the layout is the same on every instruction set. Options off: no labels / no legend.
AnnotationLayout layout_annotations(const Figure& figure, const Camera& camera);

}  // namespace screwmesh::raytrace

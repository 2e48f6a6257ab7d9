// Text through Pango: one way of setting it, so that measuring and drawing agree on every surface.
#include "text.h"

#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace screwmesh::raytrace {

namespace {

// Hinting snaps outlines and advances to the device's pixel grid: off, so that the PNG and the
// PDF at the same dpi set the text alike and a label measures the same on every surface.
void set_unhinted(PangoContext* context) {
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(context, o);
  cairo_font_options_destroy(o);
  pango_context_set_round_glyph_positions(context, FALSE);
}

struct LayoutDeleter {
  void operator()(PangoLayout* l) const { g_object_unref(l); }
};
using Layout = std::unique_ptr<PangoLayout, LayoutDeleter>;

// Pango's <sub> sizes the subscript from the font's metrics in device units, which shrinks it
// to nothing on a scaled PDF page: an explicit span instead, 0.7 of the size, lowered 0.2 of it
// (sizes in 1024ths of a user unit, the context's resolution being 72).
std::string explicit_subscripts(const std::string& markup, double size) {
  char open[96];
  std::snprintf(open, sizeof open, "<span size=\"%d\" rise=\"%d\">", int(std::lround(0.7 * size * PANGO_SCALE)),
                int(std::lround(-0.2 * size * PANGO_SCALE)));
  std::string out;
  for (std::size_t i = 0; i < markup.size();) {
    if (markup.compare(i, 5, "<sub>") == 0) out += open, i += 5;
    else if (markup.compare(i, 6, "</sub>") == 0) out += "</span>", i += 6;
    else out += markup[i++];
  }
  return out;
}

// A layout of `markup` for drawing on cr. Markup that Pango refuses is set as plain text.
Layout make_layout(cairo_t* cr, const std::string& text, const TextStyle& style) {
  const std::string markup = explicit_subscripts(text, style.size);
  PangoContext* context = pango_cairo_create_context(cr);
  set_unhinted(context);
  pango_cairo_context_set_resolution(context, 72.0);  // a point is a user unit
  Layout layout(pango_layout_new(context));
  g_object_unref(context);
  PangoFontDescription* font = pango_font_description_from_string(style.font.c_str());
  pango_font_description_set_absolute_size(font, style.size * PANGO_SCALE);
  if (style.bold) pango_font_description_set_weight(font, PANGO_WEIGHT_BOLD);
  pango_layout_set_font_description(layout.get(), font);
  pango_font_description_free(font);
  if (!pango_parse_markup(markup.c_str(), -1, 0, nullptr, nullptr, nullptr, nullptr))
    pango_layout_set_text(layout.get(), markup.c_str(), -1);
  else
    pango_layout_set_markup(layout.get(), markup.c_str(), -1);
  return layout;
}

double srgb_channel(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

}  // namespace

geom::Vec3 to_srgb(const geom::Vec3& l) {
  return {srgb_channel(l.x()), srgb_channel(l.y()), srgb_channel(l.z())};
}

TextExtent measure_text(const std::string& markup, const TextStyle& style) {
  // Unhinted metrics do not depend on the surface: a 1×1 image serves for every target.
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  PangoRectangle ink, logical;
  {
    const Layout layout = make_layout(cr, markup, style);
    pango_layout_get_extents(layout.get(), &ink, &logical);
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return {double(logical.width) / PANGO_SCALE, double(logical.height) / PANGO_SCALE};
}

void draw_text(cairo_t* cr, const std::string& markup, const TextStyle& style, double x, double y,
               const geom::Vec3& color, double halo) {
  const Layout layout = make_layout(cr, markup, style);
  cairo_save(cr);
  cairo_move_to(cr, x, y);
  if (halo > 0) {
    pango_cairo_layout_path(cr, layout.get());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 2 * halo);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    cairo_move_to(cr, x, y);
  }
  const geom::Vec3 c = to_srgb(color);
  cairo_set_source_rgb(cr, c.x(), c.y(), c.z());
  pango_cairo_show_layout(cr, layout.get());
  cairo_restore(cr);
}

}  // namespace screwmesh::raytrace

// Labels, leaders, marks and the legend as Cairo paths and Pango text.
#include "annotate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "text.h"

namespace screwmesh::raytrace {

namespace {

void set_color(cairo_t* cr, const Vec3& linear) {
  const Vec3 c = to_srgb(linear);
  cairo_set_source_rgb(cr, c.x(), c.y(), c.z());
}

// A label's text colour: its object's, as dark as the object looks lit (the rods and surfaces
// are shaded to about 0.6 of their albedo), so that light colours still read on white.
Vec3 text_color(const Vec3& linear) { return 0.6 * linear; }

// The point of box b nearest (x, y): where a leader line meets the label.
void nearest_on_box(const PixelBox& b, double& x, double& y) {
  x = std::clamp(x, b.x0, b.x1);
  y = std::clamp(y, b.y0, b.y1);
}

// A leader from the anchor to the label, over a white halo of its own.
void draw_leader(cairo_t* cr, const PlacedLabel& l, double em) {
  double x = l.anchor_x, y = l.anchor_y;
  nearest_on_box(l.box, x, y);
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_move_to(cr, l.anchor_x, l.anchor_y);
  cairo_line_to(cr, x, y);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 0.16 * em);
  cairo_stroke_preserve(cr);
  set_color(cr, text_color(l.color));
  cairo_set_line_width(cr, 0.06 * em);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_mark(cairo_t* cr, const PlacedLabel& l, double em) {
  cairo_save(cr);
  cairo_arc(cr, l.anchor_x, l.anchor_y, 0.22 * em, 0, 2 * M_PI);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 0.12 * em);
  cairo_stroke_preserve(cr);
  set_color(cr, text_color(l.color));
  cairo_fill(cr);
  cairo_restore(cr);
}

void draw_legend(cairo_t* cr, const AnnotationLayout& layout) {
  if (layout.legend.empty()) return;
  const PixelBox& b = layout.legend_box;
  const double em = layout.legend_px, pad = 0.4 * em;
  cairo_save(cr);
  cairo_rectangle(cr, b.x0, b.y0, b.width(), b.height());
  cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 0.06 * em);
  cairo_stroke(cr);
  const TextStyle style{layout.font, em};
  double y = b.y0 + pad;
  for (const LegendEntry& e : layout.legend) {
    const double row = std::max(measure_text(e.text, style).height, 1.2 * em);
    const double mid = y + 0.5 * row, sx = b.x0 + pad;
    set_color(cr, e.color);
    if (e.swatch == LegendEntry::Swatch::surface) {
      cairo_rectangle(cr, sx, mid - 0.45 * em, 1.6 * em, 0.9 * em);
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, 0.28 * em);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_move_to(cr, sx + 0.15 * em, mid);
      cairo_line_to(cr, sx + 1.45 * em, mid);
      cairo_stroke(cr);
    }
    const TextExtent t = measure_text(e.text, style);
    draw_text(cr, e.text, style, sx + 2.2 * em, mid - 0.5 * t.height, Vec3(0.05, 0.05, 0.05), 0);
    y += row;
  }
  cairo_restore(cr);
}

}  // namespace

void draw_annotations(cairo_t* cr, const AnnotationLayout& layout) {
  const double em = layout.font_px;
  for (const PlacedLabel& l : layout.labels)
    if (l.leader) draw_leader(cr, l, em);
  for (const PlacedLabel& l : layout.labels)
    if (l.mark) draw_mark(cr, l, em);
  const TextStyle style{layout.font, em};
  const double halo = 0.15 * em;
  for (const PlacedLabel& l : layout.labels)
    draw_text(cr, l.text, style, l.box.x0 + halo, l.box.y0 + halo, text_color(l.color), halo);
  draw_legend(cr, layout);
}

cairo_surface_t* to_cairo(const Image& image) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(y) * std::size_t(stride));
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.at(x, y);
      const unsigned a = p[3];
      // Premultiplied, rounded: exact for opaque pixels.
      const auto pm = [a](unsigned c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (pm(p[0]) << 16) | (pm(p[1]) << 8) | pm(p[2]);
    }
  }
  cairo_surface_mark_dirty(s);
  return s;
}

Image from_cairo(cairo_surface_t* s, bool has_alpha) {
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  Image image(w, h, has_alpha);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::size_t(y) * std::size_t(stride));
    for (int x = 0; x < w; ++x) {
      const std::uint32_t v = row[x];
      const unsigned a = v >> 24;
      const auto un = [a](unsigned c) { return a == 0 ? 0u : std::min(255u, (c * 255 + a / 2) / a); };
      std::uint8_t* p = &image.rgba[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      p[0] = std::uint8_t(un((v >> 16) & 255)), p[1] = std::uint8_t(un((v >> 8) & 255));
      p[2] = std::uint8_t(un(v & 255)), p[3] = std::uint8_t(has_alpha ? a : 255);
    }
  }
  return image;
}

Image annotated(const Image& image, const AnnotationLayout& layout) {
  if (layout.labels.empty() && layout.legend.empty()) return image;
  cairo_surface_t* s = to_cairo(image);
  cairo_t* cr = cairo_create(s);
  draw_annotations(cr, layout);
  cairo_destroy(cr);
  Image out = from_cairo(s, image.has_alpha);
  cairo_surface_destroy(s);
  return out;
}

}  // namespace screwmesh::raytrace

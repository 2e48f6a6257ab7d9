// PDF and SVG pages through Cairo: the picture as an image, the text as vectors.
#include "figure_page.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "annotate.h"
#include "screwmesh/core/atomic_output.h"

namespace screwmesh::raytrace {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Cairo names an SVG's surfaces, images, patterns, clips and masks by a counter global to the
// process ("surface157"), so the same page would differ with what was drawn before it: the
// names renumbered from 1 in the order they first appear. They stand after `"` or `#` only
// (base64 image data holds neither).
std::string renumbered_ids(const std::string& svg) {
  static const std::regex id("([\"#])(surface|image|pattern|clip|mask|source)([0-9]+)");
  std::map<std::string, int> number;  // "image161" → 1
  std::map<std::string, int> count;   // "image" → names of that kind so far
  std::string out;
  auto last = svg.cbegin();
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out.append(last, m[0].first);
    const std::string key = m[2].str() + m[3].str();
    const auto [at, fresh] = number.emplace(key, 0);
    if (fresh) at->second = ++count[m[2].str()];
    out += m[1].str() + m[2].str() + std::to_string(at->second);
    last = m[0].second;
  }
  out.append(last, svg.cend());
  return out;
}

}  // namespace

void write_page(const Image& picture, const AnnotationLayout& layout, double dpi,
                FigureFormat format, const std::filesystem::path& path) {
  const double points = 72.0 / dpi;  // a pixel in PostScript points
  const double w = picture.width * points, h = picture.height * points;
  std::string bytes;
  cairo_surface_t* page = nullptr;
  if (format == FigureFormat::pdf) {
    page = cairo_pdf_surface_create_for_stream(append, &bytes, w, h);
    // No dates: the same figure is the same bytes on every run.
    cairo_pdf_surface_set_metadata(page, CAIRO_PDF_METADATA_CREATOR, "screwmesh");
    cairo_pdf_surface_set_metadata(page, CAIRO_PDF_METADATA_CREATE_DATE, "");
  } else {
    page = cairo_svg_surface_create_for_stream(append, &bytes, w, h);
    cairo_svg_surface_set_document_unit(page, CAIRO_SVG_UNIT_PT);
  }
  cairo_t* cr = cairo_create(page);
  cairo_scale(cr, points, points);  // user units: the picture's pixels
  cairo_surface_t* image = to_cairo(picture);
  cairo_set_source_surface(cr, image, 0, 0);
  // Pixels drawn as squares (no smoothing by the viewer): the page rasterised at dpi is the PNG.
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_surface_destroy(image);
  draw_annotations(cr, layout);
  cairo_destroy(cr);
  cairo_surface_finish(page);
  const cairo_status_t status = cairo_surface_status(page);
  cairo_surface_destroy(page);
  if (status != CAIRO_STATUS_SUCCESS)
    throw core::OutputError(path.string() + ": cannot draw the page: " + cairo_status_to_string(status));
  if (format == FigureFormat::svg) bytes = renumbered_ids(bytes);
  core::AtomicOutput out;
  {
    std::ofstream file(out.temporary_for(path), std::ios::binary);
    file.write(bytes.data(), std::streamsize(bytes.size()));
    if (!file.flush()) throw core::OutputError(path.string() + ": cannot write the page");
  }
  out.commit();
}

}  // namespace screwmesh::raytrace

// A figure's page fields from the spec.
#include "screwmesh/spec/figure_page_spec.h"

#include <cmath>
#include <cstdio>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/core/error.h"

namespace screwmesh::spec {

using core::InputError;

namespace {

bool read_bool(const nlohmann::json& j, const std::string& path) {
  if (!j.is_boolean()) throw InputError(path, "expected true or false");
  return j.get<bool>();
}

double in_range(const nlohmann::json& j, const std::string& path, double lo, double hi, const char* unit) {
  const double x = read_number(j, path);
  if (!(x >= lo && x <= hi)) {
    char text[96];
    std::snprintf(text, sizeof text, "must be in [%g, %g]%s", lo, hi, unit);
    throw InputError(path, text);
  }
  return x;
}

}  // namespace

void read_figure_page(const nlohmann::json& j, const std::string& path, pipeline::FigureRequest& f) {
  if (j.contains("format")) {
    const std::string at = child_path(path, "format");
    if (!j["format"].is_string()) throw InputError(at, "expected one of png, pdf, svg");
    try {
      f.format = raytrace::figure_format(j["format"].get<std::string>());
    } catch (const InputError& e) {
      throw InputError(at, e.reason);
    }
  }
  if (j.contains("dpi")) f.text.dpi = in_range(j["dpi"], child_path(path, "dpi"), 36, 2400, " pixels an inch");
  if (j.contains("size_mm")) {
    const std::string at = child_path(path, "size_mm");
    if (j.contains("width") || j.contains("height"))
      throw InputError(at, "give either size_mm or width and height, not both");
    const auto& s = j["size_mm"];
    if (!s.is_array() || s.size() != 2) throw InputError(at, "expected [width, height] in millimetres");
    int px[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string ak = index_path(at, k);
      const double mm = in_range(s[k], ak, 1, 2000, " mm");
      px[k] = int(std::lround(mm / 25.4 * f.text.dpi));
      if (px[k] < 1 || px[k] > 16384) throw InputError(ak, "is more than 16384 pixels at this dpi");
    }
    f.width = px[0];
    f.height = px[1];
  }
  if (j.contains("labels")) f.text.labels = read_bool(j["labels"], child_path(path, "labels"));
  if (j.contains("legend")) f.text.legend = read_bool(j["legend"], child_path(path, "legend"));
  if (j.contains("font_pt")) f.text.font_pt = in_range(j["font_pt"], child_path(path, "font_pt"), 3, 36, " points");
  if (j.contains("opacity")) {
    const std::string at = child_path(path, "opacity");
    if (!j["opacity"].is_object()) throw InputError(at, "expected an object of part name → opacity");
    for (const auto& [part, value] : j["opacity"].items()) {
      const std::string ap = child_path(at, part);
      const double x = read_number(value, ap);
      if (!(x > 0 && x <= 1)) throw InputError(ap, "must be in (0, 1]");
      f.opacity[part] = x;
    }
  }
}

}  // namespace screwmesh::spec

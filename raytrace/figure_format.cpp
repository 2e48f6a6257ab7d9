// The figure file formats by name (figure.h); apart from figure.cpp so that the spec's readers
// (and the fuzz target built from them) need no Cairo or Embree.
#include <string>
#include <vector>

#include "screwmesh/core/error.h"
#include "screwmesh/raytrace/figure.h"

namespace screwmesh::raytrace {

const std::vector<std::string>& figure_format_names() {
  static const std::vector<std::string> names = {"png", "pdf", "svg"};
  return names;
}

FigureFormat figure_format(const std::string& name) {
  if (name == "png") return FigureFormat::png;
  if (name == "pdf") return FigureFormat::pdf;
  if (name == "svg") return FigureFormat::svg;
  throw core::InputError("format", "\"" + name + "\" is not one of png, pdf, svg");
}

std::string figure_extension(FigureFormat format) {
  return "." + figure_format_names()[std::size_t(format)];
}

}  // namespace screwmesh::raytrace

// Figures: automatic framing, render, PNG.
#include "screwmesh/raytrace/figure.h"

#include <cstdio>

#include "annotate.h"
#include "figure_page.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/raytrace/png.h"

namespace screwmesh::raytrace {

namespace {

std::vector<Vec3> framing_points(const Figure& f) {
  // Mesh vertices and line points; the thin tubes' radii fit in the margin.
  std::vector<Vec3> points;
  for (const auto& p : f.parts)
    if (!p.mesh.empty()) points.insert(points.end(), p.mesh.vertices.begin(), p.mesh.vertices.end());
  for (const auto& l : f.lines) points.insert(points.end(), l.points.begin(), l.points.end());
  return points;
}

Camera frame(const Figure& f, const std::vector<Vec3>& points) {
  return frame_camera(points, f.view, f.projection, f.options.width, f.options.height, f.margin);
}

// The picture and the layout of its labels, through the figure's camera.
struct Rendered {
  Image picture;
  AnnotationLayout layout;
};
// Each part's opacity from the figure's table; InputError("opacity.NAME") outside (0, 1].
std::vector<double> part_opacity(const Figure& f) {
  if (f.opacity.empty()) return {};
  std::vector<double> out;
  for (const core::Part& p : f.parts) {
    const auto it = f.opacity.find(p.name);
    out.push_back(it == f.opacity.end() ? 1.0 : it->second);
  }
  for (const auto& [name, value] : f.opacity)
    if (!(value > 0 && value <= 1)) throw core::InputError("opacity." + name, "must be in (0, 1]");
  return out;
}

Rendered render_layers(const Figure& figure, RenderStats* stats) {
  const Scene scene(figure.parts, figure.lines, 35.0, Device::process(), part_opacity(figure));
  const Camera camera = figure.camera
                            ? *figure.camera
                            : frame_camera(scene.framing_points(), figure.view, figure.projection,
                                           figure.options.width, figure.options.height,
                                           figure.margin);
  return {render(scene, camera, figure.options, stats), layout_annotations(figure, camera)};
}

}  // namespace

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

Camera frame_figure(const Figure& figure) { return frame(figure, framing_points(figure)); }

Camera frame_sequence(const std::vector<Figure>& frames) {
  std::vector<Vec3> points;
  for (const auto& f : frames) {
    const auto p = framing_points(f);
    points.insert(points.end(), p.begin(), p.end());
  }
  return frames.empty() ? Camera{} : frame(frames.front(), points);
}

Image render_figure(const Figure& figure, RenderStats* stats) {
  const Rendered r = render_layers(figure, stats);
  return annotated(r.picture, r.layout);
}

void write_figure(const Figure& figure, const std::filesystem::path& path, RenderStats* stats) {
  const Rendered r = render_layers(figure, stats);
  if (figure.format == FigureFormat::png)
    write_png(annotated(r.picture, r.layout), path);
  else
    write_page(r.picture, r.layout, figure.text.dpi, figure.format, path);
}

std::vector<std::filesystem::path> write_sequence(const std::vector<Figure>& frames,
                                                  const std::filesystem::path& dir,
                                                  const std::string& stem) {
  const Camera shared = frame_sequence(frames);
  std::vector<std::filesystem::path> paths;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    Figure frame = frames[i];
    if (!frame.camera) frame.camera = shared;
    char number[32];
    std::snprintf(number, sizeof number, "-%04zu", i);
    paths.push_back(dir / (stem + number + figure_extension(frame.format)));
    write_figure(frame, paths.back());
  }
  return paths;
}

}  // namespace screwmesh::raytrace

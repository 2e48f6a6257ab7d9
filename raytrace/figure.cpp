// Figures: automatic framing, render, PNG.
#include "screwmesh/raytrace/figure.h"

#include <cmath>
#include <cstdio>

#include "annotate.h"
#include "figure_page.h"
#include "screwmesh/core/error.h"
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

// `narrow`, framed for an image `narrow_width` wide, widened to `width` on the right: the same
// picture on the left, a blank strip beside it. The window is read back from the camera's rays.
Camera widened(const Camera& narrow, int narrow_width, int width, int height) {
  const double grow = double(width) / double(narrow_width);
  const Vec3 fwd = narrow.forward(), right = narrow.right(), up = narrow.up();
  const auto direction = [&](float sx, float sy) {
    const CameraRay r = narrow.ray(sx, sy);
    return Vec3(r.dx, r.dy, r.dz);
  };
  if (narrow.projection() == Projection::orthographic) {
    const CameraRay o = narrow.ray(0, 0), e = narrow.ray(1, 0);
    const Vec3 origin(o.ox, o.oy, o.oz);
    const double half_w = (Vec3(e.ox, e.oy, e.oz) - origin).dot(right);
    // Origins one unit in front of the centre: the same plane as before.
    const Vec3 centre = origin + (grow - 1.0) * half_w * right + fwd;
    return Camera::orthographic(centre, View::from(-fwd, up), 2.0 * narrow.half_height_at(1.0),
                                double(width) / height, 1.0);
  }
  const auto on_plane = [&](float sx, float sy) {  // at unit distance along forward
    const Vec3 d = direction(sx, sy);
    return Vec3(d / d.dot(fwd));
  };
  const Vec3 c = on_plane(0, 0);
  const double tan_w = (on_plane(1, 0) - c).dot(right), tan_h = (on_plane(0, 1) - c).dot(up);
  const double shift_x = (c - fwd).dot(right), shift_y = (c - fwd).dot(up);
  return Camera::perspective_window(narrow.eye(), fwd, up, grow * tan_w, tan_h,
                                    shift_x + (grow - 1.0) * tan_w, shift_y);
}

// The camera that frames `points` from the figure's view. When the legend would cover any of
// the drawing (0.5 % of its box), the drawing is framed narrower and the legend gets the strip
// beside it (at most 40 % of the width; a wider legend stays over the drawing).
Camera framed_beside_legend(const Figure& f, std::span<const Vec3> points) {
  const int w = f.options.width, h = f.options.height;
  const Camera framed = frame_camera(points, f.view, f.projection, w, h, f.margin);
  if (!f.text.legend || f.legend.empty()) return framed;
  Figure legend_only = f;
  legend_only.text.labels = false;
  const AnnotationLayout trial = layout_annotations(legend_only, framed);
  const int strip = int(std::ceil(trial.legend_box.width() + 1.2 * trial.font_px));
  if (trial.legend.empty() || trial.legend_cover < 0.005 || 5 * strip > 2 * w) return framed;  // at most 40 % of the width
  const Camera narrow = frame_camera(points, f.view, f.projection, w - strip, h, f.margin);
  return widened(narrow, w - strip, w, h);
}

Rendered render_layers(const Figure& figure, RenderStats* stats) {
  const Scene scene(figure.parts, figure.lines, 35.0, Device::process(), part_opacity(figure));
  const Camera camera = figure.camera ? *figure.camera : framed_beside_legend(figure, scene.framing_points());
  return {render(scene, camera, figure.options, stats), layout_annotations(figure, camera)};
}

}  // namespace

Camera frame_figure(const Figure& figure) {
  const std::vector<Vec3> points = framing_points(figure);
  return framed_beside_legend(figure, points);
}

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

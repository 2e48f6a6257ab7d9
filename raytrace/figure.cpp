// Figures: automatic framing, render, PNG.
#include "screwmesh/raytrace/figure.h"

#include <cstdio>

#include "screwmesh/raytrace/png.h"
#include "screwmesh/geom/vec.h"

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

}  // namespace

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
  const Scene scene(figure.parts, figure.lines);
  const Camera camera = figure.camera
                            ? *figure.camera
                            : frame_camera(scene.framing_points(), figure.view, figure.projection,
                                           figure.options.width, figure.options.height,
                                           figure.margin);
  return render(scene, camera, figure.options, stats);
}

void write_figure(const Figure& figure, const std::filesystem::path& path, RenderStats* stats) {
  write_png(render_figure(figure, stats), path);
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
    std::snprintf(number, sizeof number, "-%04zu.png", i);
    paths.push_back(dir / (stem + number));
    write_figure(frame, paths.back());
  }
  return paths;
}

}  // namespace screwmesh::raytrace

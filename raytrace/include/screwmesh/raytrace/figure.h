#pragma once
// Figure: the renderer's front door for other code — geometry, a view and a look in; an image
// or a PNG file out. The camera frames the geometry automatically unless one is given (an image
// sequence shares one camera framed on all its frames, see frame_sequence).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/image.h"
#include "screwmesh/raytrace/render.h"
#include "screwmesh/raytrace/scene.h"
#include "screwmesh/core/part.h"

namespace screwmesh::raytrace {

struct Figure {
  std::string name;                    // what the figure shows, e.g. "ramahi-tokad-fig2"
  std::vector<core::Part> parts;
  std::vector<Polyline> lines;
  View view = View::isometric();
  Projection projection = Projection::perspective;
  double margin = 0.05;                // blank border, fraction of the image size a side
  std::optional<Camera> camera;        // overrides the automatic framing
  RenderOptions options;               // size, samples, background, light, lines …
};

// The camera that frames the figure's geometry from its view.
Camera frame_figure(const Figure& figure);
// One camera for all frames of a sequence: framed on the union of their geometry, from the
// first frame's view, projection, margin and size.
Camera frame_sequence(const std::vector<Figure>& frames);

// The figure's image.
Image render_figure(const Figure& figure, RenderStats* stats = nullptr);
// Renders the figure and writes it as PNG (atomically) to path.
void write_figure(const Figure& figure, const std::filesystem::path& path,
                  RenderStats* stats = nullptr);

// An image sequence (an animation's frames): every frame rendered through frame_sequence's
// one camera (unless a frame brings its own) and written to dir/stem-0000.png, -0001.png, …;
// returns the paths. Each file is written atomically; dir must exist.
std::vector<std::filesystem::path> write_sequence(const std::vector<Figure>& frames,
                                                  const std::filesystem::path& dir,
                                                  const std::string& stem);

}  // namespace screwmesh::raytrace

#pragma once
// Figure: the renderer's front door for other code — geometry, a view and a look in; an image
// or a PNG file out. The camera frames the geometry automatically unless one is given (an image
// sequence shares one camera framed on all its frames, see frame_sequence).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "screwmesh/raytrace/annotation.h"
#include "screwmesh/raytrace/camera.h"
#include "screwmesh/raytrace/image.h"
#include "screwmesh/raytrace/render.h"
#include "screwmesh/raytrace/scene.h"
#include "screwmesh/core/part.h"

namespace screwmesh::raytrace {

// The file a figure is written as: a PNG, or a page (PDF, SVG) of width / dpi by height / dpi
// inches holding the rendered picture as an image and the labels and legend as vectors on top.
enum class FigureFormat { png, pdf, svg };
// "png", "pdf", "svg", in that order; the file extension of each is "." + its name.
const std::vector<std::string>& figure_format_names();
// The format named `name`; InputError("format") for any other name.
FigureFormat figure_format(const std::string& name);
// ".png", ".pdf" or ".svg".
std::string figure_extension(FigureFormat format);

struct Figure {
  std::string name;                    // what the figure shows, e.g. "ramahi-tokad-fig2"
  std::vector<core::Part> parts;
  // See-through parts: part name → opacity in (0, 1] (Scene); parts not named are opaque.
  std::map<std::string, double> opacity;
  std::vector<Polyline> lines;
  View view = View::isometric();
  Projection projection = Projection::perspective;
  double margin = 0.05;                // blank border, fraction of the image size a side
  std::optional<Camera> camera;        // overrides the automatic framing
  RenderOptions options;               // size, samples, background, light, lines …
  std::vector<Mark> marks;             // named points, labelled (lines are labelled by their own label)
  std::vector<LegendEntry> legend;     // colours to names, in order
  FigureText text;                     // labels and legend on or off, font, size, dpi
  FigureFormat format = FigureFormat::png;
};

// The camera that frames the figure's geometry from its view, and leaves its legend a strip of
// its own on the right when it would cover any of the drawing (0.5 % of its box): the camera it
// renders with.
Camera frame_figure(const Figure& figure);
// One camera for all frames of a sequence: framed on the union of their geometry, from the
// first frame's view, projection, margin and size.
Camera frame_sequence(const std::vector<Figure>& frames);

// The figure's image as its PNG holds it: the render with the labels and legend drawn on it.
Image render_figure(const Figure& figure, RenderStats* stats = nullptr);
// Renders the figure and writes it (atomically) to path in figure.format.
void write_figure(const Figure& figure, const std::filesystem::path& path,
                  RenderStats* stats = nullptr);

// An image sequence (an animation's frames): every frame rendered through frame_sequence's
// one camera (unless a frame brings its own) and written to dir/stem-0000.png, -0001.png, …;
// returns the paths. Each file is written atomically; dir must exist.
std::vector<std::filesystem::path> write_sequence(const std::vector<Figure>& frames,
                                                  const std::filesystem::path& dir,
                                                  const std::string& stem);

}  // namespace screwmesh::raytrace

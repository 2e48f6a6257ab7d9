// Label layout: a footprint of the drawing on a coarse grid, the legend in its emptiest corner,
// then each label greedily at the best free place around its object.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "screwmesh/raytrace/annotation.h"
#include "screwmesh/raytrace/figure.h"
#include "text.h"

namespace screwmesh::raytrace {

namespace {

// Which cells of the image the drawing covers: parts' triangles and lines' tubes projected by
// screwmesh in double precision, so that the layout is a function of the geometry only.
class Footprint {
 public:
  Footprint(int width, int height, int cell)
      : cell_(cell), nx_((width + cell - 1) / cell), ny_((height + cell - 1) / cell),
        covered_(std::size_t(nx_) * std::size_t(ny_), 0) {}

  void triangle(const std::array<double, 6>& p) {
    const double x0 = std::min({p[0], p[2], p[4]}), x1 = std::max({p[0], p[2], p[4]});
    const double y0 = std::min({p[1], p[3], p[5]}), y1 = std::max({p[1], p[3], p[5]});
    const int cx0 = clamp_x(x0), cx1 = clamp_x(x1), cy0 = clamp_y(y0), cy1 = clamp_y(y1);
    if (x1 < 0 || y1 < 0 || x0 >= nx_ * cell_ || y0 >= ny_ * cell_) return;
    for (int k = 0; k < 3; ++k) point(p[2 * k], p[2 * k + 1]);
    const double area = (p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1]);
    if (area == 0) return;
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) {
        const double x = (cx + 0.5) * cell_, y = (cy + 0.5) * cell_;
        const double w0 = (p[2] - x) * (p[5] - y) - (p[4] - x) * (p[3] - y);
        const double w1 = (p[4] - x) * (p[1] - y) - (p[0] - x) * (p[5] - y);
        const double w2 = (p[0] - x) * (p[3] - y) - (p[2] - x) * (p[1] - y);
        const bool in = area > 0 ? (w0 >= 0 && w1 >= 0 && w2 >= 0) : (w0 <= 0 && w1 <= 0 && w2 <= 0);
        if (in) covered_[index(cx, cy)] = 1;
      }
  }
  // A thick segment from (ax, ay) to (bx, by) of half width r pixels.
  void segment(double ax, double ay, double bx, double by, double r) {
    const double len = std::hypot(bx - ax, by - ay);
    const int steps = std::max(1, int(std::ceil(2.0 * len / cell_)));
    for (int s = 0; s <= steps; ++s) {
      const double t = double(s) / steps, x = ax + t * (bx - ax), y = ay + t * (by - ay);
      for (double dy = -r; dy <= r + 1e-9; dy += std::max(1.0, 0.5 * cell_))
        for (double dx = -r; dx <= r + 1e-9; dx += std::max(1.0, 0.5 * cell_)) point(x + dx, y + dy);
      point(x, y);
    }
  }
  void point(double x, double y) {
    if (x < 0 || y < 0 || x >= nx_ * cell_ || y >= ny_ * cell_) return;
    covered_[index(int(x / cell_), int(y / cell_))] = 1;
  }
  // The fraction of the box's cells the drawing covers.
  double covered(const PixelBox& b) const {
    const int cx0 = clamp_x(b.x0), cx1 = clamp_x(b.x1 - 1e-9), cy0 = clamp_y(b.y0), cy1 = clamp_y(b.y1 - 1e-9);
    int n = 0, c = 0;
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) ++n, c += covered_[index(cx, cy)];
    return n ? double(c) / n : 0.0;
  }

 private:
  int clamp_x(double x) const { return std::clamp(int(std::floor(x / cell_)), 0, nx_ - 1); }
  int clamp_y(double y) const { return std::clamp(int(std::floor(y / cell_)), 0, ny_ - 1); }
  std::size_t index(int cx, int cy) const { return std::size_t(cy) * std::size_t(nx_) + std::size_t(cx); }
  int cell_, nx_, ny_;
  std::vector<std::uint8_t> covered_;
};

// Pixel position of world point p through the camera; false behind the eye.
struct Projector {
  const Camera& camera;
  double width, height;
  bool operator()(const Vec3& p, double& x, double& y, double* depth = nullptr) const {
    double sx, sy, d;
    camera.project(p, sx, sy, d);
    if (depth) *depth = d;
    if (!(d > 0) && camera.projection() == Projection::perspective) return false;
    x = 0.5 * (sx + 1.0) * width;
    y = 0.5 * (1.0 - sy) * height;
    return std::isfinite(x) && std::isfinite(y);
  }
  // Pixels a world length spans at depth d.
  double pixels(double length, double depth) const {
    return length * 0.5 * height / std::max(camera.half_height_at(depth), 1e-300);
  }
};

// The automatic tube radius of Scene: 0.3 % of the scene's diagonal.
double automatic_radius(const Figure& f) {
  Bounds3 b;
  for (const auto& p : f.parts)
    for (const auto& v : p.mesh.vertices) b.extend(v);
  for (const auto& l : f.lines)
    for (const auto& v : l.points) b.extend(v);
  return 0.003 * b.diagonal();
}

Footprint footprint(const Figure& f, const Projector& to_px, int cell) {
  Footprint fp(int(to_px.width), int(to_px.height), cell);
  for (const auto& part : f.parts) {
    const auto& m = part.mesh;
    std::vector<double> xy(2 * m.vertices.size());
    std::vector<std::uint8_t> ok(m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) ok[i] = to_px(m.vertices[i], xy[2 * i], xy[2 * i + 1]);
    for (const auto& t : m.triangles) {
      if (!ok[t[0]] || !ok[t[1]] || !ok[t[2]]) continue;
      fp.triangle({xy[2 * t[0]], xy[2 * t[0] + 1], xy[2 * t[1]], xy[2 * t[1] + 1], xy[2 * t[2]], xy[2 * t[2] + 1]});
    }
  }
  const double auto_radius = automatic_radius(f);
  for (const auto& l : f.lines)
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      double ax, ay, bx, by, d;
      if (!to_px(l.points[i], ax, ay, &d) || !to_px(l.points[i + 1], bx, by)) continue;
      fp.segment(ax, ay, bx, by, to_px.pixels(l.radius > 0 ? l.radius : auto_radius, d));
    }
  return fp;
}

// A point of the polyline at fraction t of its length.
Vec3 along(const std::vector<Vec3>& points, double t) {
  double total = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) total += (points[i + 1] - points[i]).norm();
  double at = t * total;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double len = (points[i + 1] - points[i]).norm();
    if (at <= len && len > 0) return points[i] + (at / len) * (points[i + 1] - points[i]);
    at -= len;
  }
  return points.back();
}

// The legend's rows and box, set in the corner whose box covers least of the drawing.
void place_legend(const Figure& f, const Footprint& fp, AnnotationLayout& out) {
  if (!f.text.legend || f.legend.empty()) return;
  const double em = out.legend_px, pad = 0.4 * em;
  const TextStyle style{out.font, em};
  double w = 0, h = 0;
  for (const auto& e : f.legend) {
    const TextExtent t = measure_text(e.text, style);
    w = std::max(w, t.width);
    h += std::max(t.height, 1.2 * em);
  }
  w += 2 * pad + 2.2 * em;  // swatch 1.6 em and a gap
  h += 2 * pad;
  const double m = 0.6 * out.font_px;  // from the image's edge
  const std::array<PixelBox, 4> corners = {
      PixelBox{out.width - m - w, m, out.width - m, m + h},                // top right first
      PixelBox{m, m, m + w, m + h},                                        // top left
      PixelBox{out.width - m - w, out.height - m - h, out.width - m, out.height - m},
      PixelBox{m, out.height - m - h, m + w, out.height - m}};
  double best = std::numeric_limits<double>::infinity();
  for (const PixelBox& b : corners) {
    if (!b.inside(out.width, out.height)) continue;
    const double c = fp.covered(b);
    if (c < best - 1e-12) best = c, out.legend_box = b;
  }
  if (best < std::numeric_limits<double>::infinity()) out.legend = f.legend, out.legend_cover = best;
}

// A label to place: its text, colour and the pixel points of its object it may stand beside,
// best first.
struct Wanted {
  std::string text;
  Vec3 color;
  std::vector<std::array<double, 2>> anchors;
  double reach = 0;  // half the object's width in pixels: the gap starts beyond it
  bool mark = false;
  int line = -1;
};

std::vector<Wanted> wanted_labels(const Figure& f, const Projector& to_px, double em) {
  std::vector<Wanted> out;
  const double inset = 0.5 * em;
  const auto inside = [&](double x, double y) {
    return x >= inset && y >= inset && x <= to_px.width - inset && y <= to_px.height - inset;
  };
  const double auto_radius = automatic_radius(f);
  // Near the ends first, where lines stand clear of the surfaces they cross, then inward.
  static constexpr double kFractions[] = {0.93, 0.07, 0.85, 0.15, 0.75, 0.25, 0.62, 0.38, 0.5};
  for (std::size_t i = 0; i < f.lines.size(); ++i) {
    const Polyline& l = f.lines[i];
    if (l.label.empty() || l.points.size() < 2) continue;
    Wanted w{l.label, l.color, {}, 0, false, int(i)};
    for (const double t : kFractions) {
      double x, y, d;
      if (to_px(along(l.points, t), x, y, &d) && inside(x, y)) {
        w.anchors.push_back({x, y});
        w.reach = std::max(w.reach, to_px.pixels(l.radius > 0 ? l.radius : auto_radius, d));
      }
    }
    out.push_back(std::move(w));
  }
  for (const Mark& m : f.marks) {
    if (m.label.empty()) continue;
    Wanted w{m.label, m.color, {}, 0.25 * em, true, -1};
    double x, y;
    if (to_px(m.position, x, y) && inside(x, y)) w.anchors.push_back({x, y});
    out.push_back(std::move(w));
  }
  return out;
}

// The best free box for w: around each anchor, in eight directions, at growing gaps.
bool place_label(const Wanted& w, const Footprint& fp, const std::vector<PixelBox>& taken,
                 double em, AnnotationLayout& out) {
  const TextExtent t = measure_text(w.text, TextStyle{out.font, out.font_px});
  const double halo = 0.15 * em, bw = t.width + 2 * halo, bh = t.height + 2 * halo;
  static constexpr double kDirs[8][2] = {{1, -1}, {1, 0}, {1, 1}, {0, -1}, {0, 1}, {-1, -1}, {-1, 0}, {-1, 1}};
  static constexpr double kGaps[] = {0.25, 0.9, 1.8, 3.0, 4.5};  // em beyond the object
  double best = std::numeric_limits<double>::infinity();
  PlacedLabel chosen;
  for (std::size_t a = 0; a < w.anchors.size(); ++a) {
    const double ax = w.anchors[a][0], ay = w.anchors[a][1];
    for (std::size_t g = 0; g < std::size(kGaps); ++g) {
      const double gap = w.reach + kGaps[g] * em;
      for (const auto& d : kDirs) {
        // The box's nearest side (or corner) `gap` from the anchor along d.
        const double cx = ax + d[0] * (gap + 0.5 * bw), cy = ay + d[1] * (gap + 0.5 * bh);
        const PixelBox b{cx - 0.5 * bw, cy - 0.5 * bh, cx + 0.5 * bw, cy + 0.5 * bh};
        if (!b.inside(out.width, out.height)) continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const PixelBox& o) { return o.overlaps(b); })) continue;
        // Cover of the drawing weighs most; then the distance; then the anchor's rank.
        const double score = 8.0 * fp.covered(b) + 0.5 * kGaps[g] + 0.15 * double(a);
        if (score < best - 1e-12) {
          best = score;
          chosen = {w.text, w.color, b, ax, ay, false, w.mark, w.line};
        }
      }
    }
  }
  if (!(best < std::numeric_limits<double>::infinity())) return false;
  // A leader joins a label that stands off its object by more than half an em.
  const PixelBox& b = chosen.box;
  const double dx = std::max({b.x0 - chosen.anchor_x, 0.0, chosen.anchor_x - b.x1});
  const double dy = std::max({b.y0 - chosen.anchor_y, 0.0, chosen.anchor_y - b.y1});
  chosen.leader = std::hypot(dx, dy) > 0.5 * em;
  out.labels.push_back(std::move(chosen));
  return true;
}

}  // namespace

AnnotationLayout layout_annotations(const Figure& f, const Camera& camera) {
  AnnotationLayout out;
  out.width = f.options.width;
  out.height = f.options.height;
  out.font_px = f.text.font_pt * f.text.dpi / 72.0;
  out.legend_px = 0.8 * out.font_px;
  out.font = f.text.font;
  if (!f.text.legend && !f.text.labels) return out;
  const Projector to_px{camera, out.width, out.height};
  const int cell = std::max(2, int(std::lround(0.25 * out.font_px)));
  const Footprint fp = footprint(f, to_px, cell);
  place_legend(f, fp, out);
  if (!f.text.labels) return out;
  std::vector<PixelBox> taken;
  if (!out.legend.empty()) taken.push_back(out.legend_box);
  const double em = out.font_px;
  for (const Wanted& w : wanted_labels(f, to_px, em)) {
    if (!place_label(w, fp, taken, em, out)) {
      out.unplaced.push_back(w.text);
      continue;
    }
    const PixelBox& b = out.labels.back().box;  // and a hair's breadth around it
    taken.push_back({b.x0 - 0.1 * em, b.y0 - 0.1 * em, b.x1 + 0.1 * em, b.y1 + 0.1 * em});
  }
  return out;
}

}  // namespace screwmesh::raytrace

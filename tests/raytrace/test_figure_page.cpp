// PDF and SVG pages (issue 17): valid for Debian's own readers (poppler's pdftocairo and pdfinfo,
// librsvg's rsvg-convert), of the size asked for, with the text as embedded fonts, and
// rasterised at the page's dpi the same picture as the PNG.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/raytrace/figure.h"
#include "screwmesh/raytrace/png.h"
#include "scratch_dir.h"
#include "simple_meshes.h"

namespace {

using namespace screwmesh;
using namespace screwmesh::raytrace;
using geom::Vec3;

using FigurePage = test::ScratchDir;

// A sphere, a labelled axis through it, a named point and a legend, 340 × 200 pixels at 144 dpi.
Figure labelled_sphere() {
  Figure f;
  f.name = "page";
  f.parts.push_back({"sphere", test::sphere_mesh(Vec3::Zero(), 1.0), Vec3(0.8, 0.3, 0.2)});
  f.lines.push_back({{Vec3(-2, 0, 0), Vec3(2, 0, 0)}, Vec3(0.1, 0.2, 0.7), 0.04, "S<sub>12</sub>"});
  f.marks.push_back({Vec3(0, 0, 1), "Y<sub>1</sub>", Vec3(0.1, 0.1, 0.1)});
  f.legend.push_back({"sphere", Vec3(0.8, 0.3, 0.2), LegendEntry::Swatch::surface});
  f.legend.push_back({"axis S<sub>12</sub>", Vec3(0.1, 0.2, 0.7)});
  f.options.width = 340;
  f.options.height = 200;
  f.options.threads = 2;
  f.text.dpi = 144;
  return f;
}

// Runs a shell command; its standard output.
std::string output_of(const std::string& command, int& status) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  status = ::pclose(p);
  return out;
}

// Mean |Δ| over the RGB channels of the pixels both images have (alpha composited over white),
// and the fraction of pixels with a channel more than 32 levels apart.
struct Difference {
  double mean = 0, far = 0;
};
Difference difference(const Image& a, const Image& b) {
  const int w = std::min(a.width, b.width), h = std::min(a.height, b.height);
  const auto over_white = [](const Image& im, int x, int y, int c) {
    const auto p = im.at(x, y);
    return (p[c] * p[3] + 255 * (255 - p[3])) / 255.0;
  };
  double sum = 0;
  long far = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double worst = 0;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(over_white(a, x, y, c) - over_white(b, x, y, c));
        sum += d;
        worst = std::max(worst, d);
      }
      far += worst > 32;
    }
  return {sum / (3.0 * w * h), double(far) / (double(w) * h)};
}

TEST_F(FigurePage, PdfAndSvgAreValidAndRasteriseToThePngsPicture) {
  Figure f = labelled_sphere();
  write_figure(f, dir / "page.png");
  f.format = FigureFormat::pdf;
  write_figure(f, dir / "page.pdf");
  f.format = FigureFormat::svg;
  write_figure(f, dir / "page.svg");
  const Image png = read_png(dir / "page.png");
  ASSERT_EQ(png.width, 340);

  int status = -1;
  const std::string info = output_of("pdfinfo '" + (dir / "page.pdf").string() + "' 2>&1", status);
  ASSERT_EQ(status, 0) << info;
  // 340 × 200 pixels at 144 dpi: 170 × 100 points.
  EXPECT_NE(info.find("Page size:       170 x 100 pts"), std::string::npos) << info;
  const std::string fonts = output_of("pdffonts '" + (dir / "page.pdf").string() + "' 2>&1", status);
  ASSERT_EQ(status, 0) << fonts;
  EXPECT_NE(fonts.find("CMUSerif"), std::string::npos) << fonts;  // the labels are text, not pixels

  const std::string ppm = output_of("pdftocairo -r 144 -png -singlefile '" + (dir / "page.pdf").string() + "' '" +
                                        (dir / "from-pdf").string() + "' 2>&1", status);
  ASSERT_EQ(status, 0) << ppm;
  const std::string rsvg = output_of("rsvg-convert --dpi-x 144 --dpi-y 144 -o '" + (dir / "from-svg.png").string() +
                                         "' '" + (dir / "page.svg").string() + "' 2>&1", status);
  ASSERT_EQ(status, 0) << rsvg;
  for (const char* name : {"from-pdf.png", "from-svg.png"}) {
    SCOPED_TRACE(name);
    const Image r = read_png(dir / name);
    EXPECT_NEAR(r.width, png.width, 1);
    EXPECT_NEAR(r.height, png.height, 1);
    // The same picture: the render's pixels land on the PNG's; only the text's antialiasing
    // (another rasteriser) differs, at its edges.
    const Difference d = difference(r, png);
    EXPECT_LT(d.mean, 1.5) << "mean " << d.mean << ", far " << d.far;
    EXPECT_LT(d.far, 0.01) << "mean " << d.mean << ", far " << d.far;
  }
}

TEST_F(FigurePage, WithoutTextThePageIsThePictureExactly) {
  Figure f = labelled_sphere();
  f.text.labels = f.text.legend = false;
  write_figure(f, dir / "page.png");
  f.format = FigureFormat::pdf;
  write_figure(f, dir / "page.pdf");
  int status = -1;
  output_of("pdftocairo -r 144 -png -singlefile '" + (dir / "page.pdf").string() + "' '" + (dir / "r").string() + "'",
            status);
  ASSERT_EQ(status, 0);
  const Image r = read_png(dir / "r.png"), png = read_png(dir / "page.png");
  ASSERT_EQ(r.width, png.width);
  ASSERT_EQ(r.height, png.height);
  EXPECT_LT(difference(r, png).mean, 0.05);
}

TEST_F(FigurePage, TheSameFigureIsTheSameBytes) {
  Figure f = labelled_sphere();
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  for (const FigureFormat format : {FigureFormat::png, FigureFormat::pdf, FigureFormat::svg}) {
    f.format = format;
    const std::string ext = figure_extension(format);
    write_figure(f, dir / ("a" + ext));
    write_figure(f, dir / ("b" + ext));
    EXPECT_EQ(bytes(dir / ("a" + ext)), bytes(dir / ("b" + ext))) << ext;
  }
}

TEST(FigureFormat, NamesAndExtensions) {
  EXPECT_EQ(figure_format("pdf"), FigureFormat::pdf);
  EXPECT_EQ(figure_extension(FigureFormat::svg), ".svg");
  EXPECT_THROW(figure_format("eps"), core::InputError);
}

}  // namespace

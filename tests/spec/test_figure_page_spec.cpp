// A spec figure's page fields (issue 17): format, size in millimetres at a dpi, labels and
// legend on or off, font size, see-through parts; bad values refused naming their field.
#include <gtest/gtest.h>

#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/spec/run_spec.h"

namespace screwmesh::spec {
namespace {

// A spec of the screws task with one figure whose extra fields are `figure` (JSON members).
json spec_with_figure(const std::string& figure) {
  return parse_json(R"({"task": {"screws": [
      {"direction": [1, 0, 0], "point": [0, 0, 0], "pitch": 0.2},
      {"direction": [0, 1, 0], "point": [0, 0, 1], "pitch": -0.3}]},
    "figures": [{"preset": "perez-gracia-fig3.1")" + figure + "}]}",
                    "spec");
}

std::string refused_field(const std::string& figure) {
  try {
    parse_run_spec(spec_with_figure(figure));
  } catch (const core::InputError& e) {
    return e.field_path;
  }
  return "(accepted)";
}

TEST(FigurePageSpec, DefaultsAreAPngWithLabelsAndLegend) {
  const auto f = parse_run_spec(spec_with_figure("")).job.figures.at(0);
  EXPECT_EQ(f.format, raytrace::FigureFormat::png);
  EXPECT_TRUE(f.text.labels);
  EXPECT_TRUE(f.text.legend);
  EXPECT_EQ(f.text.dpi, 192);
  EXPECT_TRUE(f.opacity.empty());
}

TEST(FigurePageSpec, SizeInMillimetresAtADpiSetsThePixels) {
  const auto f = parse_run_spec(spec_with_figure(
      R"(, "format": "pdf", "size_mm": [85, 50], "dpi": 300, "labels": false, "legend": false,
         "font_pt": 9, "opacity": {"cylindroid": 0.3})")).job.figures.at(0);
  EXPECT_EQ(f.format, raytrace::FigureFormat::pdf);
  EXPECT_EQ(f.width, 1004);  // 85 mm / 25.4 · 300 = 1003.9
  EXPECT_EQ(f.height, 591);  // 50 mm: 590.6
  EXPECT_FALSE(f.text.labels);
  EXPECT_FALSE(f.text.legend);
  EXPECT_EQ(f.text.font_pt, 9);
  EXPECT_EQ(f.opacity.at("cylindroid"), 0.3);
}

TEST(FigurePageSpec, BadFieldsAreRefusedByName) {
  EXPECT_EQ(refused_field(R"(, "format": "eps")"), "figures[0].format");
  EXPECT_EQ(refused_field(R"(, "dpi": 10)"), "figures[0].dpi");
  EXPECT_EQ(refused_field(R"(, "size_mm": [85])"), "figures[0].size_mm");
  EXPECT_EQ(refused_field(R"(, "size_mm": [85, -1])"), "figures[0].size_mm[1]");
  EXPECT_EQ(refused_field(R"(, "size_mm": [85, 50], "width": 640)"), "figures[0].size_mm");
  EXPECT_EQ(refused_field(R"(, "labels": 1)"), "figures[0].labels");
  EXPECT_EQ(refused_field(R"(, "font_pt": 100)"), "figures[0].font_pt");
  EXPECT_EQ(refused_field(R"(, "opacity": {"cylindroid": 0})"), "figures[0].opacity.cylindroid");
  EXPECT_EQ(refused_field(R"(, "opacity": 0.5)"), "figures[0].opacity");
}

}  // namespace
}  // namespace screwmesh::spec

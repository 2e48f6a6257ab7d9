#include "screwmesh/report/report_html.h"

#include <filesystem>

#include "screwmesh/report/html_text.h"
#include "screwmesh/report/report_guide.h"
#include "report_sources.h"
#include "screwmesh/report/report_tables.h"

namespace screwmesh::report {

using spec::dumped;

namespace {

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\">\n<h2>" + title + "</h2>\n" + body + "</section>\n";
}

// A manifest value in a cell naming its pointer into manifest.json (data-manifest).
std::string manifest_cell(const json& manifest, const std::string& ptr) {
  return "<td class=\"num\" data-manifest=\"" + ptr + "\">" +
         html_escape(value_text(manifest.at(json::json_pointer(ptr)))) + "</td>";
}

std::string link(const std::string& path) {
  return "<a href=\"" + html_escape(url_path(path)) + "\">" + html_escape(path) + "</a>";
}

std::string view_section(const ReportPage& page) {
  if (!page.view) return section("view", "3D view", "<p class=\"note\">This run wrote no solid to show.</p>\n");
  if (!page.viewer_bundled)
    return section("view", "3D view",
                   "<p class=\"note\" id=\"no-view\">No 3D view: three.js (.node/report/three-viewer.js, made by "
                   "scripts/setup) was not found when this report was written. Every number, figure and file is "
                   "below.</p>\n");
  const ReportView& v = *page.view;
  std::string body = "<div id=\"viewer\"><canvas id=\"view-canvas\" aria-label=\"3D view of " + html_escape(v.source) +
                     "\"></canvas></div>\n";
  if (v.moves) {
    body +=
        "<div id=\"controls\"><button id=\"play\" type=\"button\">Pause</button>\n"
        "<label for=\"angle\">input angle θ</label> <input id=\"angle\" type=\"range\" min=\"0\" max=\"0\" step=\"any\" "
        "value=\"0\"> <output id=\"angle-value\" for=\"angle\"></output></div>\n"
        "<p class=\"note\">The linkage of " + link(v.source) +
        " moving through its animation <code>cycle</code>; θ is the input joint's angle from the build pose "
        "(position 1). Drag to turn, scroll to zoom.</p>\n";
  } else {
    body += "<p class=\"note\" id=\"still\">" + html_escape(v.why_still) + " The view shows " + link(v.source) +
            ", standing still. Drag to turn, scroll to zoom.</p>\n";
  }
  return section("view", "3D view", body);
}

std::string task_section(const json& spec, const json& report) {
  std::string body;
  if (spec.contains("description") && spec["description"].is_string())
    body += "<p id=\"description\">" + html_escape(spec["description"].get<std::string>()) + "</p>\n";
  body += "<p>Task kind: <code>" + html_escape(report.value("task_kind", "")) + "</code></p>\n";
  if (spec.contains("task")) body += "<pre id=\"task-json\">" + html_escape(dumped(spec["task"])) + "</pre>\n";
  body += "<details><summary>The whole job spec</summary><pre id=\"spec-json\">" + html_escape(dumped(spec)) +
          "</pre></details>\n";
  return section("task", "The task as given", body);
}

bool shows_as_image(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".png" || ext == ".svg" || ext == ".jpg";
}

std::string figures_section(const json& manifest) {
  std::string body;
  const json& figures = manifest["figures"];
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const std::string path = figures[i]["path"].get<std::string>();
    const std::string caption = link(path) + ", " + value_text(figures[i]["width"]) + " × " +
                                value_text(figures[i]["height"]) + " px";
    body += "<figure>";
    if (shows_as_image(path))
      body += "<a href=\"" + html_escape(url_path(path)) + "\"><img src=\"" + html_escape(url_path(path)) +
              "\" alt=\"" + html_escape(path) + "\"></a>";
    body += "<figcaption>" + caption + "</figcaption></figure>\n";
  }
  if (figures.empty()) body = "<p class=\"note\">The spec asked for no figure.</p>\n";
  return section("figures", "Figures", "<div class=\"figures\">\n" + body + "</div>\n");
}

std::string files_section(const json& report, const json& manifest) {
  std::string rows;
  const json& outputs = manifest["outputs"];
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string p = "/outputs/" + std::to_string(i);
    const bool valid = outputs[i]["valid"].get<bool>();
    rows += "<tr><td>" + link(outputs[i]["path"].get<std::string>()) + "</td><td>" +
            html_escape(outputs[i]["part"].get<std::string>()) + "</td><td>" +
            html_escape(outputs[i]["format"].get<std::string>()) + "</td>" + manifest_cell(manifest, p + "/triangles") +
            "<td data-manifest=\"" + p + "/valid\" class=\"" + (valid ? "pass\">✓ valid" : "fail\">✗ invalid") +
            "</td></tr>\n";
  }
  std::string body =
      "<table id=\"files\">\n<caption>Mesh files, each checked closed, 2-manifold, outward, free of "
      "self-intersections and of positive volume before it was written</caption>\n"
      "<tr><th>file</th><th>part</th><th>format</th><th>triangles</th><th>validity</th></tr>\n" + rows + "</table>\n";
  body += "<p>Also: " + link("report.json") + " (every number above) and " + link("manifest.json") + " (this list).</p>\n";
  return section("files", "Files", body + parts_guide(report, manifest));
}

}  // namespace

std::string report_html(const ReportPage& page) {
  ReportTables tables(page.report, page.units);
  const std::string results = tables.results();
  const std::string proof = tables.proof();
  const std::string verdict = tables.all_pass() ? "<p class=\"pass\" id=\"verdict\">Every residual is within its tolerance.</p>\n"
                                                : "<p class=\"fail\" id=\"verdict\">A residual exceeds its tolerance.</p>\n";
  const std::string title = page.spec.contains("description") && page.spec["description"].is_string()
                                ? page.spec["description"].get<std::string>()
                                : "screwmesh run";
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                     html_escape(title) + "</title>\n<style>\n" + std::string(kReportCss) + "</style>\n</head>\n<body>\n";
  html += "<header><h1>screwmesh run report</h1>\n<nav><a href=\"#view\">3D view</a> · <a href=\"#task\">task</a> · "
          "<a href=\"#results\">results</a> · <a href=\"#proof\">proof</a> · <a href=\"#figures\">figures</a> · "
          "<a href=\"#files\">files</a> · <a href=\"#other\">every other number</a></nav></header>\n<main>\n";
  html += view_section(page);
  html += task_section(page.spec, page.report);
  html += section("results", "Results",
                  "<p class=\"note\">Numbers to ten significant digits, residuals to two in scientific notation; "
                  "hover a number for its full value, as report.json holds it. u is the task's length unit.</p>\n" + results);
  html += section("proof", "Proof", proof + (proof.starts_with("<table") ? verdict : ""));
  html += figures_section(page.manifest);
  html += files_section(page.report, page.manifest);
  html += section("other", "Every other number", tables.rest());
  html += "</main>\n";
  if (page.view && page.viewer_bundled)
    html += "<script src=\"report-assets/three-viewer.js\"></script>\n<script src=\"report-assets/view.js\"></script>\n"
            "<script>\n" + std::string(kReportViewerJs) + "</script>\n";
  return html + "</body>\n</html>\n";
}

}  // namespace screwmesh::report

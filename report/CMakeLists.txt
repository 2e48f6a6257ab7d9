# screwmesh_report: a run's report as text — report.json from the typed pipeline::Report, and
# report.html (its tables, the parts' guide, its three.js view's page) from the same values. It
# writes no file: output/ puts them in the output folder.
screwmesh_module(report)
target_link_libraries(screwmesh_report PUBLIC screwmesh_spec nlohmann_json::nlohmann_json)
# report.html's style and script, compiled in from report/assets/.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css SCREWMESH_REPORT_CSS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/viewer.js SCREWMESH_REPORT_JS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS assets/report.css assets/viewer.js)
configure_file(assets/report_sources.h.in ${CMAKE_CURRENT_BINARY_DIR}/report_sources.h @ONLY)
target_include_directories(screwmesh_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# screwmesh_cli: the subcommands as a library (so that tests call them in-process), and the
# screwmesh executable, whose main.cpp is the only file that includes CLI11.
file(GLOB SCREWMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SCREWMESH_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(screwmesh_cli STATIC ${SCREWMESH_CLI_SOURCES})
target_include_directories(screwmesh_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(TBB REQUIRED)
target_link_libraries(screwmesh_cli PRIVATE TBB::tbb)
target_compile_definitions(screwmesh_cli PRIVATE SCREWMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# report.html (write_report.h): its style and script compiled in from cli/report/, and the
# three.js bundle scripts/setup makes, found here unless $SCREWMESH_REPORT_BUNDLE says otherwise.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report/report.css SCREWMESH_REPORT_CSS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer.js SCREWMESH_REPORT_JS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS report/report.css report/viewer.js)
configure_file(report/report_sources.h.in ${CMAKE_CURRENT_BINARY_DIR}/report_sources.h @ONLY)
target_include_directories(screwmesh_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(screwmesh_cli PRIVATE
  SCREWMESH_REPORT_BUNDLE="${PROJECT_SOURCE_DIR}/.node/report/three-viewer.js")
target_link_libraries(screwmesh_cli PUBLIC screwmesh_geom nlohmann_json::nlohmann_json
  PRIVATE screwmesh_warnings)

add_executable(screwmesh main.cpp)
target_compile_definitions(screwmesh PRIVATE SCREWMESH_VERSION="${PROJECT_VERSION}")
target_link_libraries(screwmesh PRIVATE screwmesh_cli CLI11::CLI11 screwmesh_warnings)

# The subcommands call every library module.
target_link_libraries(screwmesh_cli PUBLIC screwmesh_mesh screwmesh_export screwmesh_raytrace screwmesh_figures
  screwmesh_pipeline)

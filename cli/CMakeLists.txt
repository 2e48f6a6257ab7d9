# screwmesh_cli: the subcommands as a library (so that tests call them in-process), and the
# screwmesh executable, whose main.cpp is the only file that includes CLI11. It turns argv into
# the library modules' options and calls them (docs/architecture.md): dispatch, progress, the
# worker process and its signals, exit codes.
file(GLOB SCREWMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SCREWMESH_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(screwmesh_cli STATIC ${SCREWMESH_CLI_SOURCES})
target_include_directories(screwmesh_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(TBB REQUIRED)
target_link_libraries(screwmesh_cli PUBLIC screwmesh_spec screwmesh_output screwmesh_sweep
  PRIVATE TBB::tbb screwmesh_warnings)
target_compile_definitions(screwmesh_cli PRIVATE SCREWMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(screwmesh main.cpp)
target_compile_definitions(screwmesh PRIVATE SCREWMESH_VERSION="${PROJECT_VERSION}")
target_link_libraries(screwmesh PRIVATE screwmesh_cli CLI11::CLI11 screwmesh_warnings)

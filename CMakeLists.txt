cmake_minimum_required(VERSION 3.25)
project(screwmesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SCREWMESH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SCREWMESH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SCREWMESH_BUILD_FUZZ "Build the libFuzzer target (needs clang++) and its bounded test" ON)
option(SCREWMESH_BUILD_PYTHON "Build the Python module screwmesh (pybind11, python/)" ON)
# The Python module is a shared object that links the static libraries, so they are compiled
# position-independent; the run writes the same bytes either way (docs/python.md, "Building").
if(SCREWMESH_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/Warnings.cmake)
include(cmake/ScrewmeshModule.cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)

# Data flows one way: core -> geom (kinematics, then meshing in geom/mesh) -> export, cad (STEP),
# raytrace -> figures -> pipeline -> spec (JSON) -> report -> output (the output folder), sweep -> cli
# (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(geom)
add_subdirectory(export)
add_subdirectory(cad)
add_subdirectory(raytrace)
add_subdirectory(figures)
add_subdirectory(pipeline)
add_subdirectory(spec)
add_subdirectory(report)
add_subdirectory(output)
add_subdirectory(sweep)
add_subdirectory(cli)
if(SCREWMESH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SCREWMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCREWMESH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)

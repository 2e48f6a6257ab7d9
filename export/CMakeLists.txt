# screwmesh_export: mesh files in and out. Writes STL (binary, ASCII), PLY (binary) and glTF binary
# itself, OBJ+MTL through assimp, 3MF through lib3mf (assimp 5.2's 3MF writer loses names, colours
# and precision) re-packed by libzip; reads every one of them back with readers of its own
# (read_*.cpp: every count checked, issue 19; glb JSON through nlohmann-json, 3MF packages through
# libzip from memory under a cap on inflated bytes, their XML streamed through expat). No library
# type crosses the public headers.
find_package(assimp 5.2 REQUIRED)  # not 5.2.5: Debian's config reports 5.2.4 and an exact request fails
# lib3mf 1.8 (Debian lib3mf-dev) has no CMake config; its shared library is all we need.
find_path(LIB3MF_INCLUDE_DIR Model/COM/NMR_DLLInterfaces.h PATH_SUFFIXES lib3mf REQUIRED)
find_library(LIB3MF_LIBRARY NAMES 3MF lib3MF REQUIRED)
# libzip re-packs lib3mf's output without ZIP64 fields, which assimp 5.2 cannot open (write_3mf.cpp).
# pkg-config, not find_package: Debian's libzip CMake config requires the zipcmp tools to be installed.
# read_3mf reads 3MF packages with it too. GLOBAL: the export tests edit packages with it.
find_package(PkgConfig REQUIRED)
find_package(EXPAT REQUIRED)  # the 3MF package's XML parts, streamed (xml_elements.h)
find_package(TBB REQUIRED)  # the files of a run are written in parallel (write_part_files)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip>=1.7)
add_library(screwmesh_lib3mf INTERFACE)
target_include_directories(screwmesh_lib3mf SYSTEM INTERFACE ${LIB3MF_INCLUDE_DIR})
target_link_libraries(screwmesh_lib3mf INTERFACE ${LIB3MF_LIBRARY})

screwmesh_module(export)
target_link_libraries(screwmesh_export PUBLIC screwmesh_geom
  PRIVATE assimp::assimp screwmesh_lib3mf PkgConfig::LIBZIP EXPAT::EXPAT TBB::tbb nlohmann_json::nlohmann_json)
# sqrt never sets errno on a sum of squares; without this flag GCC keeps a scalar errno check in
# the facet-normal loop and cannot vectorise it (bench_export: the writer's CPU time).
set_source_files_properties(write_stl_binary.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# The libFuzzer targets need clang (-fsanitize=fuzzer): it is compiled by a custom command with
# clang++ from the same sources as the readers, and a ctest test runs it for a bounded time from
# a corpus seeded with the samples. Where clang++ is not installed (scripts/setup installs clang)
# the two tests are still registered, and fail saying so.
find_program(SCREWMESH_CLANGXX NAMES clang++ clang++-14)
if(NOT SCREWMESH_CLANGXX)
  message(WARNING "clang++ not found: the fuzz tests fail (scripts/setup installs clang)")
  foreach(fuzz_test fuzz.json_inputs fuzz.mesh_readers)
    add_test(NAME ${fuzz_test} COMMAND sh -c "echo 'clang++ is not installed: the libFuzzer target cannot be built (scripts/setup installs clang)' >&2; exit 1")
  endforeach()
  return()
endif()

set(fuzz_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_json_inputs.cpp
  ${PROJECT_SOURCE_DIR}/spec/json_io.cpp
  ${PROJECT_SOURCE_DIR}/spec/json_stop.cpp
  ${PROJECT_SOURCE_DIR}/spec/run_spec.cpp
  ${PROJECT_SOURCE_DIR}/spec/figure_page_spec.cpp
  ${PROJECT_SOURCE_DIR}/spec/screw_json.cpp
  ${PROJECT_SOURCE_DIR}/spec/cylindroid_json.cpp
  ${PROJECT_SOURCE_DIR}/spec/cylindroid_of_line_displacement.cpp
  ${PROJECT_SOURCE_DIR}/spec/cylindroid_of_screws.cpp
  ${PROJECT_SOURCE_DIR}/spec/generator_combination_json.cpp
  ${PROJECT_SOURCE_DIR}/spec/read_task.cpp
  ${PROJECT_SOURCE_DIR}/pipeline/task.cpp
  ${PROJECT_SOURCE_DIR}/pipeline/solid.cpp
  ${PROJECT_SOURCE_DIR}/export/mesh_format.cpp
  ${PROJECT_SOURCE_DIR}/raytrace/camera.cpp
  ${PROJECT_SOURCE_DIR}/raytrace/figure_format.cpp
  ${PROJECT_SOURCE_DIR}/figures/figure_presets.cpp)
file(GLOB geom_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/geom/*.cpp)
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(fuzz_exe ${CMAKE_BINARY_DIR}/bin/fuzz_json_inputs)
add_custom_command(OUTPUT ${fuzz_exe}
  COMMAND ${SCREWMESH_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/core/include -I${PROJECT_SOURCE_DIR}/geom/include -I${PROJECT_SOURCE_DIR}/geom/mesh/include -I${PROJECT_SOURCE_DIR}/spec/include
          -I${PROJECT_SOURCE_DIR}/pipeline/include -I${PROJECT_SOURCE_DIR}/cad/include -I${PROJECT_SOURCE_DIR}/figures/include -I${PROJECT_SOURCE_DIR}/export/include -I${PROJECT_SOURCE_DIR}/raytrace/include
          -I${eigen_include} ${fuzz_sources} ${geom_sources} -o ${fuzz_exe}
  DEPENDS ${fuzz_sources} ${geom_sources}
  COMMENT "Building the libFuzzer target with clang++"
  VERBATIM)
add_custom_target(fuzz_json_inputs ALL DEPENDS ${fuzz_exe})

# Seed corpus: every sample spec, prefixed with the byte that selects the spec reader.
add_test(NAME fuzz.json_inputs
  COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzz_exe} -DSAMPLES=${PROJECT_SOURCE_DIR}/samples
          -DWORK=${CMAKE_BINARY_DIR}/fuzz -DSECONDS=30 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz.json_inputs PROPERTIES TIMEOUT 120)

# The mesh readers behind `screwmesh check` (issue 19): the same sources as screwmesh_export's
# readers, with libzip (3MF) and nlohmann-json (glb) as the export library uses them.
set(mesh_reader_sources read_mesh_bytes read_stl read_ply ply_header read_obj read_glb gltf_accessor read_3mf
    read_zip_entry threemf_model xml_elements read_text weld_vertices millimetres_per_3mf_unit)
list(TRANSFORM mesh_reader_sources PREPEND ${PROJECT_SOURCE_DIR}/export/)
list(TRANSFORM mesh_reader_sources APPEND .cpp)
set(mesh_fuzz_exe ${CMAKE_BINARY_DIR}/bin/fuzz_mesh_readers)
add_custom_command(OUTPUT ${mesh_fuzz_exe}
  COMMAND ${SCREWMESH_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/export -I${PROJECT_SOURCE_DIR}/export/include
          -I${PROJECT_SOURCE_DIR}/core/include -I${PROJECT_SOURCE_DIR}/geom/include -I${eigen_include}
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mesh_readers.cpp ${mesh_reader_sources} -lzip -lexpat -o ${mesh_fuzz_exe}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mesh_readers.cpp ${mesh_reader_sources}
  COMMENT "Building the mesh readers' libFuzzer target with clang++"
  VERBATIM)
add_custom_target(fuzz_mesh_readers ALL DEPENDS ${mesh_fuzz_exe})

# Seed corpus: tiny files of every format (tests/fuzz/seeds/mesh, each prefixed with its selector).
add_test(NAME fuzz.mesh_readers
  COMMAND ${CMAKE_COMMAND} -DFUZZER=${mesh_fuzz_exe} -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh
          -DWORK=${CMAKE_BINARY_DIR}/fuzz-mesh -DSECONDS=30 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mesh_fuzzer.cmake)
set_tests_properties(fuzz.mesh_readers PROPERTIES TIMEOUT 120)

# The libFuzzer target needs clang (-fsanitize=fuzzer): it is compiled by a custom command with
# clang++ from the same sources as the readers, and a ctest test runs it for a bounded time from
# a corpus seeded with the samples. Skipped (with a message) where clang++ is not installed.
find_program(SCREWMESH_CLANGXX NAMES clang++ clang++-14)
if(NOT SCREWMESH_CLANGXX)
  message(STATUS "clang++ not found: the fuzz test is not built")
  return()
endif()

set(fuzz_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_json_inputs.cpp
  ${PROJECT_SOURCE_DIR}/cli/json_io.cpp
  ${PROJECT_SOURCE_DIR}/cli/json_command.cpp
  ${PROJECT_SOURCE_DIR}/cli/run_spec.cpp
  ${PROJECT_SOURCE_DIR}/cli/cmd_screw.cpp
  ${PROJECT_SOURCE_DIR}/cli/cmd_cylindroid.cpp
  ${PROJECT_SOURCE_DIR}/cli/cylindroid_of_line_displacement.cpp
  ${PROJECT_SOURCE_DIR}/cli/cylindroid_of_screws.cpp
  ${PROJECT_SOURCE_DIR}/cli/generator_combination_json.cpp)
file(GLOB geom_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/geom/*.cpp)
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(fuzz_exe ${CMAKE_BINARY_DIR}/bin/fuzz_json_inputs)
add_custom_command(OUTPUT ${fuzz_exe}
  COMMAND ${SCREWMESH_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/geom/include -I${PROJECT_SOURCE_DIR}/cli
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

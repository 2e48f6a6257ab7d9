find_package(GTest REQUIRED)
include(GoogleTest)

# screwmesh_test_suite(NAME DIR LIBS...): one GoogleTest executable from every test_*.cpp in DIR.
function(screwmesh_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main screwmesh_warnings)
  target_compile_definitions(${name} PRIVATE
    SCREWMESH_EXE="$<TARGET_FILE:screwmesh>"
    SCREWMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} screwmesh)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

screwmesh_test_suite(core_tests core screwmesh_core)
screwmesh_test_suite(geom_tests geom screwmesh_geom)
screwmesh_test_suite(cli_tests cli screwmesh_cli)
# The command line's library modules (docs/architecture.md); their tests mirror them.
screwmesh_test_suite(spec_tests spec screwmesh_spec)
screwmesh_test_suite(report_tests report screwmesh_report)
screwmesh_test_suite(output_tests output screwmesh_output)
screwmesh_test_suite(sweep_tests sweep screwmesh_sweep)
# report.html in headless Chromium (issue 18, tests/report/report_browser.js): every run sample's
# page; fails, never skips, without node, playwright-core or chromium (scripts/setup installs them).
add_test(NAME report_browser COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/report/report_browser.js
         $<TARGET_FILE:screwmesh> ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser PROPERTIES TIMEOUT 600)
# Data flows one way: no module includes one above it (docs/architecture.md).
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
# The repository stands alone: no file names a path or document outside it (docs/cli.md …).
add_test(NAME self_contained COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.sh ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_graph COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_include_graph.sh ${PROJECT_SOURCE_DIR})
# The README's table of what the samples produce is what they produce (scripts/sample-table).
add_test(NAME readme_samples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_samples.sh
         $<TARGET_FILE:screwmesh> ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_samples PROPERTIES TIMEOUT 300 LABELS samples)
# A suite per library module.
foreach(suite mesh export raytrace figures pipeline)
  screwmesh_test_suite(${suite}_tests ${suite} screwmesh_${suite})
endforeach()
# The renderer's, the presets' and the run's tests once per instruction set Embree may pick on
# users' CPUs (issue 13): one ctest each, skipped where this CPU lacks it (tests/run_with_isa.sh).
foreach(isa sse4.2 avx avx2 avx512)
  add_test(NAME isa.${isa} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_with_isa.sh ${isa}
           $<TARGET_FILE:raytrace_tests> $<TARGET_FILE:figures_tests> $<TARGET_FILE:cli_tests>)
  set_tests_properties(isa.${isa} PROPERTIES SKIP_RETURN_CODE 77 LABELS isa TIMEOUT 1200)
endforeach()
# The print parts through PrusaSlicer and admesh (issue 15); skipped without the slicer, but not
# on CI, where scripts/setup installs it.
# One ctest a sample, so that the two run side by side.
foreach(sample default run_perez_gracia_example2)
  add_test(NAME slice_print.${sample} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slice_print.sh $<TARGET_FILE:screwmesh>
           ${PROJECT_SOURCE_DIR} ${sample})
  set_tests_properties(slice_print.${sample} PROPERTIES SKIP_RETURN_CODE 77 LABELS "slicer;slow" TIMEOUT 1200)
endforeach()
# An ASCII STL of several solids (one a part) through PrusaSlicer (issue 27); fails, never skips,
# without it, as step_slicer.
add_test(NAME stl_ascii_slicer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export/stl_ascii_slicer.sh
         $<TARGET_FILE:screwmesh> ${PROJECT_SOURCE_DIR})
set_tests_properties(stl_ascii_slicer PROPERTIES LABELS slicer TIMEOUT 600)
# docs/file_formats.md's Blender words in Blender 3.4 itself (issue 27); skipped without Blender,
# which scripts/setup does not install.
add_test(NAME blender_import COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export/blender_import.sh
         $<TARGET_FILE:screwmesh> ${PROJECT_SOURCE_DIR})
set_tests_properties(blender_import PROPERTIES SKIP_RETURN_CODE 77 LABELS blender TIMEOUT 600)
# Sweeps sharded on GNU parallel, a Slurm job array and Dask, merged to one run's bytes (issue 32).
add_subdirectory(sweep)
# Solid mjcf in MuJoCo itself (issue 30, tests/mujoco): libmujoco-dev's own CMake config names
# an include folder Debian does not ship (libqhull_r), so the header and library are found by
# hand. Without MuJoCo the test is still registered, and fails saying so (scripts/setup installs it).
find_path(SCREWMESH_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(SCREWMESH_MUJOCO_LIBRARY mujoco)
if(SCREWMESH_MUJOCO_INCLUDE_DIR AND SCREWMESH_MUJOCO_LIBRARY)
  screwmesh_test_suite(mujoco_tests mujoco screwmesh_output)
  target_include_directories(mujoco_tests SYSTEM PRIVATE ${SCREWMESH_MUJOCO_INCLUDE_DIR})
  target_link_libraries(mujoco_tests PRIVATE ${SCREWMESH_MUJOCO_LIBRARY} nlohmann_json::nlohmann_json)
else()
  add_test(NAME mujoco.missing COMMAND sh -c "echo 'MuJoCo (libmujoco-dev) is not installed: the mjcf model cannot be checked (scripts/setup installs it)' >&2; exit 1")
endif()
if(SCREWMESH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
# Format step (issue 28, tests/cad): the STEP files read back by OCCT's own reader and checker,
# and by PrusaSlicer (tests/cad/step_slicer.sh; fails, never skips, without it: scripts/setup installs it).
find_package(OpenCASCADE CONFIG REQUIRED)
screwmesh_test_suite(cad_tests cad screwmesh_cad screwmesh_export screwmesh_mesh nlohmann_json::nlohmann_json
                     TKernel TKMath TKG3d TKBRep TKGeomBase TKTopAlgo TKXSBase TKSTEP)
target_include_directories(cad_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
add_test(NAME step_slicer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cad/step_slicer.sh $<TARGET_FILE:screwmesh>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(step_slicer PROPERTIES LABELS slicer TIMEOUT 600)
# FreeCAD 0.20 imports each solid (optional: skipped without freecadcmd, not installed by setup).
add_test(NAME step_freecad COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cad/step_freecad.sh $<TARGET_FILE:screwmesh>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(step_freecad PROPERTIES SKIP_RETURN_CODE 77 LABELS freecad TIMEOUT 600)
# The export suite also reads 3MF with lib3mf, the 3MF consortium's library, independently of
# screwmesh's own reader under test, and edits 3MF packages (their unit) with libzip. It reads
# files with assimp too: topology as Blender's importer sees it, and the readings of before.
find_package(assimp 5.2 REQUIRED)
target_link_libraries(export_tests PRIVATE assimp::assimp screwmesh_lib3mf PkgConfig::LIBZIP)
# The Python module's pytest suite (issue 29, tests/python, docs/python.md) on the build tree's
# package; python_install builds a wheel with pip into a fresh venv and imports it from outside
# the checkout (slow: labelled).
if(SCREWMESH_BUILD_PYTHON)
  set(python_test_env PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
      SCREWMESH_EXE=$<TARGET_FILE:screwmesh> SCREWMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      SCREWMESH_BUILD_DIR=${CMAKE_BINARY_DIR})
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -m "not install"
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_install COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -m install
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT "${python_test_env}" LABELS python TIMEOUT 600)
  set_tests_properties(python_install PROPERTIES ENVIRONMENT "${python_test_env}" LABELS "python;slow" TIMEOUT 1200)
endif()

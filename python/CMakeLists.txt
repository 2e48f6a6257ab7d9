# The Python module `screwmesh` (docs/python.md): the package python/screwmesh/ (pure Python) and
# its extension screwmesh._core (pybind11 over the library modules spec, report and output), laid out
# in the build tree as ${CMAKE_BINARY_DIR}/python/screwmesh/, importable with
# PYTHONPATH=${CMAKE_BINARY_DIR}/python; setup.py copies the same folder into the wheel.
# Debian's Python (the one with python3-numpy and pybind11-dev), not a pyenv's first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
find_package(TBB REQUIRED)

set(SCREWMESH_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/screwmesh)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (the static libraries are not LTO objects) and no strip.
pybind11_add_module(screwmesh_python MODULE NO_EXTRAS ${sources})
set_target_properties(screwmesh_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${SCREWMESH_PYTHON_PACKAGE})
target_link_libraries(screwmesh_python PRIVATE screwmesh_spec screwmesh_report screwmesh_output TBB::tbb
                      screwmesh_warnings)
# The package's Python files beside the extension, copied again whenever they change.
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/screwmesh/*.py)
foreach(f ${python_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SCREWMESH_PYTHON_PACKAGE}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SCREWMESH_PYTHON_PACKAGE}/${name}
                     DEPENDS ${f})
  list(APPEND copied ${SCREWMESH_PYTHON_PACKAGE}/${name})
endforeach()
add_custom_target(screwmesh_python_files ALL DEPENDS ${copied})
add_dependencies(screwmesh_python screwmesh_python_files)

# core: the neutral types every module exchanges (TriangleMesh, Part, InputError, AtomicOutput).
file(GLOB SCREWMESH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SCREWMESH_CORE_SOURCES)
  add_library(screwmesh_core ${SCREWMESH_CORE_SOURCES})
  set(scope PUBLIC)
  target_link_libraries(screwmesh_core PRIVATE screwmesh_warnings)
else()
  add_library(screwmesh_core INTERFACE)
  set(scope INTERFACE)
endif()
add_library(screwmesh::core ALIAS screwmesh_core)
target_include_directories(screwmesh_core ${scope}
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwmesh_core ${scope} Eigen3::Eigen)
target_compile_features(screwmesh_core ${scope} cxx_std_20)

# screwmesh_module(NAME): the library of the module whose CMakeLists.txt calls it — target
# screwmesh_NAME (alias screwmesh::NAME) from every .cpp beside that file (one concept a file), its
# public headers in include/screwmesh/NAME/ beside them: folder, target and include path agree
# (docs/architecture.md). The caller adds what the module links.
function(screwmesh_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(screwmesh_${name} ${sources})
  add_library(screwmesh::${name} ALIAS screwmesh_${name})
  target_include_directories(screwmesh_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(screwmesh_${name} PRIVATE screwmesh_warnings)
  target_compile_features(screwmesh_${name} PUBLIC cxx_std_20)
endfunction()

find_package(benchmark REQUIRED)
# One benchmark program from every bench_*.cpp here.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(screwmesh_bench ${bench_sources})
target_include_directories(screwmesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(screwmesh_bench PRIVATE screwmesh_geom benchmark::benchmark_main screwmesh_warnings)
if(TARGET screwmesh_raytrace)
  # The renderer's benchmark replays its rays through the internal headers beside its sources.
  target_link_libraries(screwmesh_bench PRIVATE screwmesh_raytrace)
  target_include_directories(screwmesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/raytrace)
endif()
if(TARGET screwmesh_export)
  target_link_libraries(screwmesh_bench PRIVATE screwmesh_export)
endif()

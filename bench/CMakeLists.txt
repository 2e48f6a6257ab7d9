find_package(benchmark REQUIRED)
# One benchmark program from every bench_*.cpp here.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(screwmesh_bench ${bench_sources})
target_include_directories(screwmesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(screwmesh_bench PRIVATE screwmesh_geom benchmark::benchmark_main screwmesh_warnings
  nlohmann_json::nlohmann_json)
# bench_limits runs the executable on the largest specs the limits accept.
target_compile_definitions(screwmesh_bench PRIVATE SCREWMESH_EXE="$<TARGET_FILE:screwmesh>"
                                                   SCREWMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(screwmesh_bench screwmesh)
# The renderer's benchmark replays its rays through the internal headers beside its sources.
target_link_libraries(screwmesh_bench PRIVATE screwmesh_raytrace)
target_include_directories(screwmesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/raytrace)
# bench_synth_json times the synth subcommand's computation (the Python module's baseline); bench_step reads
# the default spec with it.
target_link_libraries(screwmesh_bench PRIVATE screwmesh_spec)
target_link_libraries(screwmesh_bench PRIVATE screwmesh_mesh screwmesh_export screwmesh_cad)

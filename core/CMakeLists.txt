# core: the neutral types every module exchanges (TriangleMesh, Part), the error vocabulary and
# its exit codes (error.h) and the one way a file is written (AtomicOutput).
screwmesh_module(core)
target_link_libraries(screwmesh_core PUBLIC Eigen3::Eigen)

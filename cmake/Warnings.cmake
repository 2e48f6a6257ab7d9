# screwmesh_warnings: the warning set every project target compiles with.
add_library(screwmesh_warnings INTERFACE)
target_compile_options(screwmesh_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

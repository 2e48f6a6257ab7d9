# screwmesh_cad: exact B-rep solids and STEP files through OpenCASCADE 7.6, the only library that
# includes OCCT. Its public header (include/screwmesh/cad/) speaks geom's plain types only; OCCT's
# large headers stay inside the .cpp files, so no other translation unit pays for them.
find_package(OpenCASCADE CONFIG REQUIRED)
screwmesh_module(cad)
target_include_directories(screwmesh_cad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(screwmesh_cad PUBLIC screwmesh_geom
                      PRIVATE TKernel TKMath TKG3d TKGeomBase TKBRep TKTopAlgo TKPrim TKBO TKOffset TKShHealing TKXSBase TKSTEP)

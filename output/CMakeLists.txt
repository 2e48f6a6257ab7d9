# screwmesh_output: the one module that fills a run's output folder (docs/output_folder.md) — a
# job's mesh files, figures, report.json, manifest.json and report.html, staged, and the folder's
# transaction (lock, leftovers of killed runs, earlier output, all-or-nothing commit).
find_package(TBB REQUIRED)  # the checks of a job's solids run in parallel, export beside figures
screwmesh_module(output)
target_link_libraries(screwmesh_output PUBLIC screwmesh_pipeline screwmesh_spec screwmesh_report PRIVATE TBB::tbb)
# report.html's 3D view: the three.js bundle scripts/setup makes, found here unless
# $SCREWMESH_REPORT_BUNDLE says otherwise (write_report.h).
target_compile_definitions(screwmesh_output PRIVATE
  SCREWMESH_REPORT_BUNDLE="${PROJECT_SOURCE_DIR}/.node/report/three-viewer.js")

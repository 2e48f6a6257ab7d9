# Sweeps on their engines (issue 32, docs/sweeps.md): a few hundred seeded random tasks sharded in
# four under GNU parallel, as a Slurm job array (scripts/slurm-sweep.sbatch with the array's
# variables set) and as a Dask map on a LocalCluster; each merged to the bytes of one unsharded
# run. The 10,000-task runs of the same scripts are labelled slow.
set(sweep_env SCREWMESH_EXE=$<TARGET_FILE:screwmesh> SCREWMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR})
foreach(n 300 10000)
  set(suffix "")
  set(labels sweep)
  if(n GREATER 1000)
    set(suffix "_${n}")
    set(labels "sweep;slow")
  endif()
  add_test(NAME sweep_parallel${suffix} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_parallel.sh
           $<TARGET_FILE:screwmesh> ${n})
  add_test(NAME sweep_dask${suffix} COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
           -W ignore::DeprecationWarning ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_dask.py)
  set_tests_properties(sweep_parallel${suffix} sweep_dask${suffix} PROPERTIES LABELS "${labels}" TIMEOUT 600)
  set_tests_properties(sweep_dask${suffix} PROPERTIES ENVIRONMENT "${sweep_env};SWEEP_TASKS=${n}")
endforeach()
add_test(NAME sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm.sh $<TARGET_FILE:screwmesh>
         ${PROJECT_SOURCE_DIR} 300)
set_tests_properties(sweep_slurm PROPERTIES LABELS sweep TIMEOUT 300)
# A design sweep: the certified link design of a few tasks, sharded, merged to one run's bytes.
add_test(NAME sweep_parallel_design COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_parallel.sh
         $<TARGET_FILE:screwmesh> 12 design)
set_tests_properties(sweep_parallel_design PROPERTIES LABELS sweep TIMEOUT 600)

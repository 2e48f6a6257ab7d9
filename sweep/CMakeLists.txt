# screwmesh_sweep: a design study's files (docs/sweeps.md) — a task line to its result line
# through pipeline/sweep.h, batches of a task stream with resuming, the merge of shards and the
# summary.
screwmesh_module(sweep)
target_link_libraries(screwmesh_sweep PUBLIC screwmesh_pipeline screwmesh_spec)

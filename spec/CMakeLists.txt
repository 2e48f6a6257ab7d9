# screwmesh_spec: the JSON of the command line (docs/cli.md, docs/spec.md) ⇄ the library's typed
# values — a run spec to pipeline::Job, the subcommands' inputs to geom's values and their results
# back to JSON, with errors that name the JSON path.
screwmesh_module(spec)
target_link_libraries(screwmesh_spec PUBLIC screwmesh_pipeline nlohmann_json::nlohmann_json)

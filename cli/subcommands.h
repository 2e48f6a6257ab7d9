#pragma once
// Entry points of the subcommands; commands.cpp lists them in one table.
#include <string>
#include <string_view>

#include "command.h"

namespace screwmesh::cli {

// screwmesh screw, cylindroid, synth: one JSON input to spec's compute_screw, compute_cylindroid,
// compute_synth, and their result on standard output (json_command.cpp).
int run_screw(const Invocation& inv);
int run_cylindroid(const Invocation& inv);
int run_synth(const Invocation& inv);

// screwmesh run [SPEC...] --out DIR [--jobs N]: the main job; with no SPEC, samples/default.json.
int run_run(const Invocation& inv);
// The default spec: samples/default.json of the source tree the executable was built from.
std::string default_spec_path();

// screwmesh sweep TASKS --out RESULTS [--shard K/N] [--what …], --random N --seed S, merge,
// summary: a design study over many tasks (cmd_sweep.cpp, docs/sweeps.md); its usage text.
int run_sweep_command(const Invocation& inv);
std::string_view sweep_usage();

// screwmesh check FILE... [--print]: {"files": [{path, triangles, closed, manifold, outward,
// self_intersecting, volume, valid, …}]}, with --print each file's "print" (mesh::analyze_print);
// exit 0 when all are valid, 3 otherwise, 2 when a file cannot be read (nothing is printed then).
int run_check(const Invocation& inv);

}  // namespace screwmesh::cli

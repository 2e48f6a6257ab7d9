// The one table of subcommands.
#include "command.h"
#include "subcommands.h"

namespace screwmesh::cli {

std::span<const Command> commands() {
  static const Flag check_flags[] = {
      {"--print",
       "add each file's printability on an FDM printer as it stands (+Z up, the bed at its lowest "
       "point): \"print\": {verdict, parts, min_gap_mm}; the verdict does not change the exit code (3 "
       "only for an invalid mesh)",
       &Invocation::print}};
  static const Command table[] = {
      {"check", "validity of mesh files (closed, manifold, outward, self-intersection, volume)",
       Arity::many_inputs, false, run_check, "mesh file (STL, ASCII STL, OBJ, PLY, glb, 3MF)", check_flags},
      {"screw", "finite screw (Chasles) of a rigid displacement", Arity::one_input, false, run_screw},
      {"run", "the main job: geometry, meshes, exports and figures from job specs", Arity::optional_inputs,
       true, run_run},
      {"cylindroid", "the cylindroid of two screws or of a displaced line with a point", Arity::one_input,
       false, run_cylindroid},
      {"synth", "three-position synthesis of spatial RR dyads (the Bennett linkage)", Arity::one_input,
       false, run_synth},
      {"sweep", "a design study: one result a line for many tasks, sharded, resumable; merge, summary",
       Arity::own_arguments, false, run_sweep_command, sweep_usage()},
  };
  return table;
}

}  // namespace screwmesh::cli

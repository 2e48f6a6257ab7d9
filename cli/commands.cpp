// The one table of subcommands.
#include "command.h"
#include "subcommands.h"

namespace screwmesh::cli {

std::span<const Command> commands() {
  static const Command table[] = {
      {"check", "validity of mesh files (closed, manifold, outward, self-intersection, volume)",
       Arity::many_inputs, false, run_check},
      {"screw", "finite screw (Chasles) of a rigid displacement", Arity::one_input, false, run_screw},
      {"run", "the main job: geometry, meshes, exports and figures from job specs", Arity::optional_inputs,
       true, run_run},
      {"cylindroid", "the cylindroid of two screws or of a displaced line with a point", Arity::one_input,
       false, run_cylindroid},
      {"synth", "three-position synthesis of spatial RR dyads (the Bennett linkage)", Arity::one_input,
       false, run_synth},
  };
  return table;
}

}  // namespace screwmesh::cli

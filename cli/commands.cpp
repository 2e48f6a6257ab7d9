// The one table of subcommands.
#include "command.h"
#include "subcommands.h"

namespace screwmesh::cli {

std::span<const Command> commands() {
  static const Command table[] = {
      {"screw", "finite screw (Chasles) of a rigid displacement", Arity::one_input, false, run_screw},
      {"run", "the main job: geometry, meshes, exports and figures from job specs", Arity::optional_inputs,
       true, run_run},
  };
  return table;
}

}  // namespace screwmesh::cli

// The one table of subcommands.
#include "command.h"
#include "subcommands.h"

namespace screwmesh::cli {

std::span<const Command> commands() {
  static const Command table[] = {
      {"screw", "finite screw (Chasles) of a rigid displacement", Arity::one_input, false, run_screw},
  };
  return table;
}

}  // namespace screwmesh::cli

#pragma once
// The subcommands of the screwmesh executable, registered in one table (commands.cpp).
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace screwmesh::cli {

// What the command line handed to a subcommand.
struct Invocation {
  std::vector<std::string> inputs;  // FILE arguments; "-" is standard input
  std::string out_dir;              // --out DIR, where the subcommand writes files
  int jobs = 1;                     // --jobs N: specs of a batch run at most N at a time
  int threads = 0;                  // --threads N: the process's TBB threads; 0: every core
  bool print = false;               // check --print: each file's printability too
};

// A boolean option of a subcommand: --NAME sets Invocation::*member.
struct Flag {
  std::string_view name;
  std::string_view help;
  bool Invocation::*member;
};

// How a subcommand takes its arguments.
// own_arguments: every argument after the subcommand's name is handed over in inputs, for the
// subcommand to read (sweep, whose forms take different options); `inputs` is then its usage.
enum class Arity { one_input, many_inputs, optional_inputs, own_arguments };

struct Command {
  std::string_view name;
  std::string_view summary;
  Arity arity;
  bool writes_files;                 // takes --out DIR
  int (*run)(const Invocation&);     // returns the process exit code
  std::string_view inputs = "JSON input file";  // what a FILE argument is, for --help
  std::span<const Flag> flags = {};             // its boolean options
};

// Every subcommand, in the order --help lists them.
std::span<const Command> commands();

}  // namespace screwmesh::cli

// The screwmesh executable: parses the command line (CLI11 lives only here), dispatches to the
// subcommand table, and reports a failure as one line with its exit code (core::exit_code).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "screwmesh/spec/json_io.h"
#include "screwmesh/core/error.h"

#ifndef SCREWMESH_VERSION
#define SCREWMESH_VERSION "unknown"
#endif

namespace {

int fail(int code, const std::string& what) {
  std::cerr << "screwmesh: error: " << screwmesh::core::one_line(what, code) << '\n';
  return code;
}

// A subcommand bound to its CLI11 options.
struct Bound {
  const screwmesh::cli::Command* cmd;
  CLI::App* sub;
  screwmesh::cli::Invocation inv;
};

// One CLI11 subcommand a command of the table, with the options its arity and outputs need.
std::vector<std::unique_ptr<Bound>> bind_subcommands(CLI::App& app) {
  using namespace screwmesh::cli;
  std::vector<std::unique_ptr<Bound>> bound;
  for (const Command& c : commands()) {
    auto b = std::make_unique<Bound>();
    b->cmd = &c;
    b->sub = app.add_subcommand(std::string(c.name), std::string(c.summary));
    if (c.arity == Arity::own_arguments) {  // the subcommand reads the rest itself
      b->sub->prefix_command()->footer(std::string(c.inputs));
      bound.push_back(std::move(b));
      continue;
    }
    auto* opt = b->sub->add_option("inputs", b->inv.inputs, std::string(c.inputs) + ", or - for standard input");
    if (c.arity == Arity::one_input) opt->expected(1)->required();
    if (c.arity == Arity::many_inputs) opt->expected(1, -1)->required();
    if (c.arity == Arity::optional_inputs) opt->expected(0, -1);
    for (const Flag& f : c.flags) b->sub->add_flag(std::string(f.name), b->inv.*f.member, std::string(f.help));
    if (c.writes_files) {
      b->sub->add_option("--out", b->inv.out_dir, "output directory")->required();
      b->sub->add_option("--jobs", b->inv.jobs, "specs of a batch run at once (default 1)")
          ->check(CLI::Range(1, 1024));
      b->sub->add_option("--threads", b->inv.threads, "threads in all (default: every core)")
          ->check(CLI::Range(1, 1024));
    }
    bound.push_back(std::move(b));
  }
  return bound;
}

// CLI11 answers an unknown subcommand with "A subcommand is required": the message that names
// it, and the nearest, or "" when `given` is a subcommand.
std::string unknown_subcommand(const std::string& given) {
  using namespace screwmesh::cli;
  std::vector<const char*> names;
  std::string list;
  for (const Command& c : commands()) {
    if (c.name == given) return "";
    names.push_back(c.name.data());
    list += (list.empty() ? "" : ", ") + std::string(c.name);
  }
  const std::string nearest = screwmesh::spec::nearest_name(given, names);
  return "unknown subcommand \"" + given + "\"" + (nearest.empty() ? "" : " (did you mean \"" + nearest + "\"?)") +
         "; the subcommands are " + list;
}

// Runs the parsed subcommand, its failures mapped to the contract's exit codes.
int dispatch(const std::vector<std::unique_ptr<Bound>>& bound) {
  for (const auto& b : bound) {
    if (!b->sub->parsed()) continue;
    if (b->cmd->arity == screwmesh::cli::Arity::own_arguments) b->inv.inputs = b->sub->remaining();
    try {
      return b->cmd->run(b->inv);
    } catch (const std::exception& e) {
      return fail(screwmesh::core::exit_code(e), e.what());
    } catch (...) {
      return fail(screwmesh::core::exit_code(screwmesh::core::ErrorKind::internal),
                  "failed with an exception that is not a std::exception");
    }
  }
  return fail(1, "no subcommand");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"screwmesh: kinematic geometry of spatial mechanisms as valid meshes and figures"};
  app.set_version_flag("--version", std::string("screwmesh ") + SCREWMESH_VERSION);
  app.require_subcommand(1);
  const auto bound = bind_subcommands(app);
  if (argc > 1 && argv[1][0] != '-')
    if (const std::string why = unknown_subcommand(argv[1]); !why.empty())
      return fail(screwmesh::core::exit_code(screwmesh::core::ErrorKind::bad_input), why);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(screwmesh::core::exit_code(screwmesh::core::ErrorKind::bad_input), e.what());
  }
  return dispatch(bound);
}

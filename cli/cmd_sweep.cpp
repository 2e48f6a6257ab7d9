// screwmesh sweep: a design study over many three-position tasks (docs/sweeps.md, docs/cli.md).
// This file only turns the arguments into the options of the library's sweep (sweep_stream.h,
// sweep_results.h); each form is one function.
#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/core/error.h"
#include "screwmesh/spec/json_io.h"
#include "screwmesh/sweep/sweep_results.h"
#include "screwmesh/sweep/sweep_stream.h"
#include "subcommands.h"

namespace screwmesh::cli {

using spec::nearest_name;

namespace {

using core::InputError;
using spec::dumped;
using sweep::SweepCounts;
using sweep::SweepResume;
using sweep::SweepRun;

constexpr const char* kUsage =
    "usage:\n"
    "  screwmesh sweep TASKS.jsonl --out RESULTS.jsonl [--shard K/N] [--what synth|design|print]\n"
    "                  [--threads N] [--time]\n"
    "  screwmesh sweep --random N --seed S --out TASKS.jsonl\n"
    "  screwmesh sweep merge RESULTS.jsonl... --out MERGED.jsonl\n"
    "  screwmesh sweep summary RESULTS.jsonl...\n"
    "One task a line ({\"id\", \"positions\" | \"relative_screws\", options...}), one result a line;\n"
    "a rerun resumes after the last result in RESULTS; docs/sweeps.md.\n";

struct SweepArgs {
  std::string form = "run";  // run, random, merge, summary
  std::vector<std::string> inputs;
  std::optional<std::string> out;
  SweepRun run;
  int threads = 0;
  std::optional<std::uint64_t> random, seed;
};

// A whole number in [lo, hi] from text, refused naming the option.
std::uint64_t whole(const std::string& text, const std::string& option, std::uint64_t lo, std::uint64_t hi) {
  std::size_t used = 0;
  unsigned long long x = 0;
  try {
    x = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || text[0] == '-' || x < lo || x > hi)
    throw InputError(option, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got \"" + text + "\"");
  return x;
}

pipeline::SweepShard shard_of(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard", "expected K/N (1 ≤ K ≤ N), got \"" + text + "\"");
  const int n = int(whole(text.substr(slash + 1), "--shard", 1, 1000000));
  const int k = int(whole(text.substr(0, slash), "--shard", 1, std::uint64_t(n)));
  return {k, n};
}

pipeline::SweepWhat what_of(const std::string& text) {
  if (const auto w = pipeline::find_sweep_what(text)) return *w;
  throw InputError("--what", "\"" + text + "\" is not one of synth, design, print");
}

SweepArgs parse(const std::vector<std::string>& a) {
  SweepArgs s;
  std::size_t i = 0;
  if (!a.empty() && (a[0] == "merge" || a[0] == "summary")) s.form = a[i++];
  const char* const options[] = {"--out", "--shard", "--what", "--threads", "--time", "--random", "--seed", "--help"};
  for (; i < a.size(); ++i) {
    const std::string& o = a[i];
    const bool valued = o == "--out" || o == "--shard" || o == "--what" || o == "--threads" || o == "--random" || o == "--seed";
    if (valued && i + 1 == a.size()) throw InputError(o, "needs a value");
    if (o == "--out") s.out = a[++i];
    else if (o == "--shard") s.run.shard = shard_of(a[++i]);
    else if (o == "--what") s.run.what = what_of(a[++i]);
    else if (o == "--threads") s.threads = int(whole(a[++i], o, 1, 1024));
    else if (o == "--random") s.random = whole(a[++i], o, 1, 1000000000), s.form = "random";
    else if (o == "--seed") s.seed = whole(a[++i], o, 0, UINT64_MAX);
    else if (o == "--time") s.run.timed = true;
    else if (o == "--help" || o == "-h") s.form = "help";
    else if (o.size() > 1 && o[0] == '-') {
      const std::string nearest = nearest_name(o, options);
      throw InputError(o, "unknown option" + (nearest.empty() ? "" : " (did you mean " + nearest + "?)"));
    } else s.inputs.push_back(o);
  }
  return s;
}

void require_out(const SweepArgs& s) {
  if (!s.out || s.out->empty()) throw InputError("--out", "required");
}

// --random N --seed S: the task file, written whole or not at all.
int write_random(const SweepArgs& s) {
  if (!s.seed) throw InputError("--seed", "required with --random");
  if (!s.inputs.empty()) throw InputError("TASKS", "--random writes a task file; it reads none");
  require_out(s);
  core::AtomicOutput output;
  {
    std::ofstream out(output.temporary_for(*s.out), std::ios::binary);
    for (std::uint64_t i = 0; i < *s.random; ++i) out << sweep::random_task_line(*s.seed, i) << '\n';
    if (!out.flush()) throw core::OutputError("cannot write " + *s.out);
  }
  output.commit();
  return 0;
}

int merge(const SweepArgs& s) {
  if (s.inputs.empty()) throw InputError("RESULTS", "give the results files to merge");
  require_out(s);
  core::AtomicOutput output;
  {
    std::ofstream out(output.temporary_for(*s.out), std::ios::binary);
    sweep::merge_sweep_results(s.inputs, out);
    if (!out.flush()) throw core::OutputError("cannot write " + *s.out);
  }
  output.commit();
  return 0;
}

int summary(const SweepArgs& s) {
  if (s.inputs.size() != 1) throw InputError("RESULTS", "summary reads one file (merge the shards first: screwmesh sweep merge)");
  if (s.out) throw InputError("--out", "summary prints to standard output");
  std::ifstream in(s.inputs[0], std::ios::binary);
  if (!in) throw InputError("RESULTS", "cannot be read: " + s.inputs[0]);
  std::cout << dumped(sweep::sweep_summary(in)) << '\n';
  return 0;
}

// TASKS --out RESULTS: the shard's results appended after those RESULTS holds.
int run_tasks(const SweepArgs& s) {
  if (s.inputs.size() != 1) throw InputError("TASKS", s.inputs.empty() ? "give the task file" : "give one task file");
  require_out(s);
  if (s.seed) throw InputError("--seed", "goes with --random");
  std::ifstream file;
  if (s.inputs[0] != "-") {
    file.open(s.inputs[0], std::ios::binary);
    if (!file) throw InputError("TASKS", "cannot be read: " + s.inputs[0]);
  }
  const SweepResume resume = sweep::resume_point(*s.out, s.run);
  std::ofstream out(*s.out, std::ios::binary | std::ios::app);
  if (!out) throw core::OutputError("cannot write " + *s.out);
  std::optional<tbb::global_control> cap;
  if (s.threads > 0) cap.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(s.threads));
  const auto start = std::chrono::steady_clock::now();
  const SweepCounts c = sweep::run_sweep(s.inputs[0] == "-" ? std::cin : file, out, s.run, resume);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << dumped({{"lines", c.lines}, {"results", c.results}, {"errors", c.errors},
                       {"resumed_after_line", resume.after_line}, {"seconds", seconds}})
            << '\n';
  return 0;
}

}  // namespace

int run_sweep_command(const Invocation& inv) {
  const SweepArgs s = parse(inv.inputs);
  if (s.form == "help") return std::cout << kUsage, 0;
  if (s.form == "random") return write_random(s);
  if (s.form == "merge") return merge(s);
  if (s.form == "summary") return summary(s);
  return run_tasks(s);
}

std::string_view sweep_usage() { return kUsage; }

}  // namespace screwmesh::cli

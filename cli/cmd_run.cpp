// screwmesh run [SPEC...] --out DIR [--jobs N] [--threads N]: the main job (docs/cli.md), one
// folder per spec in a batch, N specs at a time, in a worker process; the output folder
// (OutputFolder) is locked, staged and committed by this one (docs/output_folder.md).
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <thread>
#include <vector>

#include <tbb/global_control.h>

#include "run_progress.h"
#include "screwmesh/core/error.h"
#include "screwmesh/output/batch_folders.h"
#include "screwmesh/output/output_folder.h"
#include "screwmesh/output/run_job.h"
#include "screwmesh/spec/json_io.h"
#include "subcommands.h"
#include "worker_process.h"

#ifndef SCREWMESH_SOURCE_DIR
#define SCREWMESH_SOURCE_DIR "."
#endif

namespace screwmesh::cli {

namespace fs = std::filesystem;
using output::JobOutcome;
using output::OutputFolder;
using spec::dumped;
using spec::json;

std::string default_spec_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path().parent_path() / "samples" / "default.json";
    if (fs::exists(beside)) return beside.string();
  }
  return (fs::path(SCREWMESH_SOURCE_DIR) / "samples" / "default.json").string();
}

namespace {

// Calls job(0 … count − 1), at most `concurrent` at a time, each on a thread of its own so that
// the TBB work inside a job is not confined to that job's share of the pool.
void run_at_most(int concurrent, std::size_t count, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) job(i);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < concurrent && std::size_t(t) < count; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
}

json outcome_json(const JobOutcome& o) {
  json j = {{"spec", o.spec}, {"out", o.out.string()}, {"ok", o.exit_code == 0},
            {"outputs", o.outputs}, {"figures", o.figures}};
  if (o.exit_code != 0) j["error"] = o.error;
  return j;
}

// The worker's outcomes as it hands them to the parent, and back.
json outcomes_json(const std::vector<JobOutcome>& outcomes) {
  json all = json::array();
  for (const JobOutcome& o : outcomes)
    all.push_back({{"spec", o.spec}, {"out", o.out.string()}, {"exit_code", o.exit_code}, {"error", o.error},
                   {"outputs", o.outputs}, {"figures", o.figures}});
  return all;
}

std::vector<JobOutcome> outcomes_of(const std::string& text) {
  const json all = json::parse(text, nullptr, false);
  if (!all.is_array()) throw core::Error(core::ErrorKind::internal, "the run's worker process handed back no result");
  std::vector<JobOutcome> out;
  for (const json& j : all)
    out.push_back({j["spec"], fs::path(j["out"].get<std::string>()), j["exit_code"], j["error"], j["outputs"],
                   j["figures"]});
  return out;
}

// A job's outcome as the user sees it: its final folder, not the staging one, in `out` and in
// the message.
JobOutcome as_committed(JobOutcome o, const fs::path& staged, const fs::path& final_dir) {
  if (const auto at = o.error.find(staged.string()); at != std::string::npos)
    o.error.replace(at, staged.string().size(), final_dir.string());
  o.out = final_dir;
  return o;
}

// The worker: every job into its staging folder, at most `jobs` at a time; the outcomes to fd.
void work(const Invocation& inv, const std::vector<std::string>& specs, const std::vector<fs::path>& roots, int fd) {
  std::vector<JobOutcome> outcomes(specs.size());
  {
    RunProgress progress(specs.size(), true);
    // --threads caps the whole process; --jobs only how many specs are in flight, each of which
    // uses every thread it can (a lone job renders on all cores).
    std::optional<tbb::global_control> cap;
    if (inv.threads > 0)
      cap.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(inv.threads));
    run_at_most(std::max(1, inv.jobs), specs.size(), [&](std::size_t i) {
      outcomes[i] = output::run_job(specs[i], roots[i], [&progress, i](double f) { progress.report(i, f); });
    });
  }
  if (!write_all(fd, dumped(outcomes_json(outcomes), -1))) std::exit(1);
}

// The one-line message and exit code of a run a signal stopped (DIR is as it was by then).
int interrupted(int signal, const fs::path& dir) {
  std::cerr << "screwmesh: error: interrupted by SIG" << sigabbrev_np(signal) << "; " << dir.string()
            << " is left as it was\n";
  return 128 + signal;
}

}  // namespace

int run_run(const Invocation& inv) {
  // From here until the commit's point of no return a held signal undoes the run (worker_process.h).
  const HeldSignals held;
  // std::filesystem cannot make "" absolute, and would say only that.
  if (inv.out_dir.empty()) throw core::InputError("--out", "is empty: name the output folder");
  std::vector<std::string> specs = inv.inputs;
  if (specs.empty()) specs.push_back(default_spec_path());
  const bool batch = specs.size() > 1;
  OutputFolder folder(inv.out_dir, batch ? OutputFolder::Layout::batch : OutputFolder::Layout::single);
  const std::vector<std::string> names = batch ? output::batch_folders(specs) : std::vector<std::string>{""};
  std::vector<fs::path> roots;
  for (const std::string& n : names) roots.push_back(n.empty() ? folder.staging() : folder.staging() / n);
  const WorkerEnd end = run_in_worker(held, [&](int fd) { work(inv, specs, roots, fd); });
  if (end.signal != 0) return interrupted(end.signal, folder.dir());
  if (!end.failure.empty()) throw core::Error(core::ErrorKind::internal, end.failure + "; " + folder.dir().string() + " is left as it was");
  std::vector<JobOutcome> outcomes = outcomes_of(end.output);
  std::vector<std::string> committed;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    outcomes[i] = as_committed(outcomes[i], roots[i], names[i].empty() ? folder.dir() : folder.dir() / names[i]);
    if (outcomes[i].exit_code == 0) {
      if (!batch)
        for (const auto& e : fs::directory_iterator(folder.staging())) committed.push_back(e.path().filename().string());
      else
        committed.push_back(names[i]);
    }
  }
  int signal = 0;
  if (std::any_of(outcomes.begin(), outcomes.end(), [](const JobOutcome& o) { return o.exit_code == 0; }) &&
      !folder.commit(committed, [&] { return (signal = held.take()) == 0; }))
    return interrupted(signal, folder.dir());
  int code = 0;
  json summary = {{"jobs", json::array()}};
  for (const JobOutcome& o : outcomes) {
    if (o.exit_code != 0) {
      std::cerr << "screwmesh: error: ";
      if (batch) std::cerr << o.spec << ": ";
      std::cerr << core::one_line(o.error, o.exit_code) << '\n';
      if (code == 0) code = o.exit_code;
    }
    summary["jobs"].push_back(outcome_json(o));
  }
  summary["ok"] = code == 0;
  std::cout << dumped(summary) << '\n';
  return code;
}

}  // namespace screwmesh::cli

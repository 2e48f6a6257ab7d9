// screwmesh run [SPEC...] --out DIR [--jobs N] [--threads N]: the main job (CONTRACT.md), one
// folder per spec in a batch, N specs at a time.
#include <atomic>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <thread>
#include <vector>

#include <tbb/global_control.h>

#include "job.h"
#include "run_progress.h"
#include "subcommands.h"

#ifndef SCREWMESH_SOURCE_DIR
#define SCREWMESH_SOURCE_DIR "."
#endif

namespace screwmesh::cli {

namespace fs = std::filesystem;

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

// Output folders of a batch: DIR/<spec stem>, made unique.
std::vector<fs::path> batch_folders(const std::vector<std::string>& specs, const fs::path& out) {
  std::vector<fs::path> dirs;
  std::map<std::string, int> seen;
  for (const std::string& s : specs) {
    std::string stem = s == "-" ? "stdin" : fs::path(s).stem().string();
    if (const int n = seen[stem]++; n > 0) stem.append("-").append(std::to_string(n + 1));
    dirs.push_back(out / stem);
  }
  return dirs;
}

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

}  // namespace

int run_run(const Invocation& inv) {
  std::vector<std::string> specs = inv.inputs;
  if (specs.empty()) specs.push_back(default_spec_path());
  const bool batch = specs.size() > 1;
  const std::vector<fs::path> dirs = batch ? batch_folders(specs, inv.out_dir)
                                           : std::vector<fs::path>{fs::path(inv.out_dir)};
  std::vector<JobOutcome> outcomes(specs.size());
  {
    RunProgress progress(specs.size(), true);
    // --threads caps the whole process; --jobs only how many specs are in flight, each of which
    // uses every thread it can (a lone job renders on all cores).
    std::optional<tbb::global_control> cap;
    if (inv.threads > 0)
      cap.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(inv.threads));
    run_at_most(std::max(1, inv.jobs), specs.size(), [&](std::size_t i) {
      outcomes[i] = run_job(specs[i], dirs[i], [&progress, i](double f) { progress.report(i, f); });
    });
  }
  int code = 0;
  json summary = {{"jobs", json::array()}};
  for (const JobOutcome& o : outcomes) {
    if (o.exit_code != 0) {
      std::cerr << "screwmesh: error: ";
      if (batch) std::cerr << o.spec << ": ";
      std::cerr << o.error << '\n';
      if (code == 0) code = o.exit_code;
    }
    summary["jobs"].push_back(outcome_json(o));
  }
  summary["ok"] = code == 0;
  std::cout << summary.dump(2) << '\n';
  return code;
}

}  // namespace screwmesh::cli

// screwmesh run [SPEC...] --out DIR [--jobs N]: the main job (CONTRACT.md), one folder per spec
// in a batch, run in parallel with TBB.
#include <filesystem>
#include <iostream>
#include <map>
#include <unistd.h>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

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
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(std::max(1, inv.jobs)));
    tbb::parallel_for(std::size_t(0), specs.size(), [&](std::size_t i) {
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

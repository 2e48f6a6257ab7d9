#pragma once
// run_job: one job of `screwmesh run` — a spec in, every output of it written into a (staging)
// folder: the mesh files and figures (write_job_files), report.json, manifest.json and
// report.html. The one module that fills the output folder.
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "screwmesh/output/write_job_files.h"

namespace screwmesh::output {

using nlohmann::json;

// What a finished job reports for the batch summary.
struct JobOutcome {
  std::string spec;                 // the spec file
  std::filesystem::path out;        // its output folder
  int exit_code = 0;                // 0, or the contract's code of its failure
  std::string error;                // the one-line message of a failure
  std::size_t outputs = 0, figures = 0;
};

// Runs spec_path into out_dir (made if missing; the run's staging, OutputFolder commits it);
// never throws (failures are in the outcome, whose `out` is out_dir). progress, when set, hears
// after each step (and 1 at the end, failed or not).
JobOutcome run_job(const std::string& spec_path, const std::filesystem::path& out_dir,
                   const JobProgress& progress = {});
// The same job from a spec already read (spec_name, for the outcome), which throws instead:
// core::InputError naming the spec's path, core::InvalidMeshError, or another exception (the
// Python module's run, python/run_in_process.cpp).
JobOutcome run_spec_json(const json& spec_json, const std::string& spec_name, const std::filesystem::path& out_dir,
                         const JobProgress& progress = {});

}  // namespace screwmesh::output

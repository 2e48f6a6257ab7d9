#pragma once
// `screwmesh run` in the caller's process, for the Python module: the same spec reader, job and
// output folder (lock, staging, all-or-nothing commit; docs/output_folder.md) as the command
// line, without its worker process, whose only work is to undo a run a signal stops: Python takes
// the signals and raises KeyboardInterrupt once the call has returned.
#include <string>

#include <nlohmann/json.hpp>

namespace screwmesh::python {

using nlohmann::json;

// Runs the job spec into out (absent, empty or an earlier run's output) and returns
// manifest.json; threads > 0 caps the TBB threads (--threads). Throws core::InputError naming the
// spec's path or "out", core::InvalidMeshError, core::OutputError or another std::exception; out is then as it was.
json run_in_process(const json& spec, const std::string& out, int threads);

// What the run of spec would write as report.json, computed without writing any file: the
// synthesis, the link design and its certificate, the print's printability analysis, the kit.
json report_of_spec(const json& spec);

}  // namespace screwmesh::python

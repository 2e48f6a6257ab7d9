#include "run_in_process.h"

#include <filesystem>
#include <optional>

#include <tbb/global_control.h>

#include "screwmesh/output/run_job.h"
#include "screwmesh/output/output_folder.h"
#include "screwmesh/report/report_json.h"
#include "screwmesh/spec/run_spec.h"
#include "screwmesh/core/error.h"

namespace screwmesh::python {

namespace fs = std::filesystem;

namespace {

// The output folder's refusals name "--out DIR", the command line's option; here the argument is out.
core::InputError as_out_argument(const core::InputError& e) {
  const std::string option = "--out ";
  if (e.field_path.rfind(option, 0) != 0) return e;
  return core::InputError("out", e.field_path.substr(option.size()) + ": " + e.reason);
}

std::optional<tbb::global_control> thread_cap(int threads) {
  std::optional<tbb::global_control> cap;
  if (threads < 0) throw core::InputError("threads", "must be 0 (every core) or positive");
  if (threads > 0) cap.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  return cap;
}

}  // namespace

json run_in_process(const json& spec, const std::string& out, int threads) {
  const auto cap = thread_cap(threads);
  try {
    if (out.empty()) throw core::InputError("out", "missing: give the output folder");
    output::OutputFolder folder(out, output::OutputFolder::Layout::single);
    output::run_spec_json(spec, "spec", folder.staging());
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder.staging())) names.push_back(e.path().filename().string());
    folder.commit(names, [] { return true; });
    return spec::read_json_input((folder.dir() / "manifest.json").string());
  } catch (const core::InputError& e) {
    throw as_out_argument(e);
  }
}

json report_of_spec(const json& spec) {
  const spec::RunSpec s = spec::parse_run_spec(spec);
  pipeline::ModelOptions options = s.job.model;
  for (const pipeline::FigureRequest& f : s.job.figures)  // as pipeline::build_job_model: figures may need the links
    options.links_shown = options.links_shown || pipeline::preset_shows_links(f.preset);
  try {
    return report::report_json(pipeline::build_model(s.job.task, options).report);
  } catch (const core::InputError& e) {
    throw spec::at_spec_path(e, s.task_kind);
  }
}

}  // namespace screwmesh::python

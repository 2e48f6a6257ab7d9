#include "screwmesh/output/run_job.h"

#include <iostream>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/core/error.h"
#include "screwmesh/output/manifest_json.h"
#include "screwmesh/output/write_report.h"
#include "screwmesh/output/write_text.h"
#include "screwmesh/report/report_json.h"
#include "screwmesh/spec/run_spec.h"

namespace screwmesh::output {

namespace fs = std::filesystem;

// spec → pipeline → files, all staged; the manifest lists what was written (docs/cli.md).
JobOutcome run_spec_json(const json& spec_json, const std::string& spec_name, const fs::path& out_dir,
                         const JobProgress& progress) {
  JobOutcome o{spec_name, out_dir, 0, "", 0, 0};
  const spec::RunSpec run = spec::parse_run_spec(spec_json);
  fs::create_directories(out_dir);
  JobFiles files;
  try {
    files = write_job_files(run.job, out_dir, progress);
  } catch (const core::InputError& e) {
    throw spec::at_spec_path(e, run.task_kind);
  }
  const json manifest = manifest_json(files);
  const json report = report::report_json(files.model.report);
  core::AtomicOutput out;
  write_text(out_dir / "report.json", spec::dumped(report) + "\n", out);
  write_text(out_dir / "manifest.json", spec::dumped(manifest) + "\n", out);
  write_report(out_dir, spec_json, report, manifest, files.model, out);  // report.html, from the same values
  out.commit();
  // A print refused by the printability analysis is no failure of the run, but the user asked for
  // it: say why on standard error too (report.json "print" has the numbers).
  if (files.model.report.print && !files.model.report.print->refusal.empty())
    std::cerr << "screwmesh: warning: print: " << files.model.report.print->refusal << '\n';
  if (const auto& kit = files.model.report.kit; kit && !kit->refusal.empty())
    std::cerr << "screwmesh: warning: kit: " << kit->refusal << '\n';
  else if (kit && !kit->support_needed.empty())
    std::cerr << "screwmesh: warning: kit: written as asked (kit_allow_support), but these links need support: "
              << kit->support_needed << '\n';
  o.outputs = files.meshes.size();
  o.figures = files.figures.size();
  return o;
}

JobOutcome run_job(const std::string& spec_path, const fs::path& out_dir, const JobProgress& progress) {
  JobOutcome o;
  try {
    o = run_spec_json(spec::read_json_input(spec_path), spec_path, out_dir, progress);
  } catch (const std::exception& e) {
    o = {spec_path, out_dir, core::exit_code(e), e.what(), 0, 0};
  }
  if (progress) progress(1.0);
  return o;
}

}  // namespace screwmesh::output

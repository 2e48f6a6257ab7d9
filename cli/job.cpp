#include "job.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "report_json.h"
#include "screwmesh/core/atomic_output.h"
#include "screwmesh/core/input_error.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::cli {

namespace fs = std::filesystem;

namespace {

// Writes text to path through `out`; every byte written, flushed and closed before it counts (a
// full disk or the file size limit is an error naming the file).
void write_text(const fs::path& path, const std::string& text, core::AtomicOutput& out) {
  const fs::path tmp = out.temporary_for(path);
  std::unique_ptr<std::FILE, decltype(&std::fclose)> f(std::fopen(tmp.c_str(), "wb"), &std::fclose);
  if (!f || std::fwrite(text.data(), 1, text.size(), f.get()) != text.size() || std::fflush(f.get()) != 0)
    throw core::OutputError(path.string() + ": " + std::strerror(errno));
  if (std::fclose(f.release()) != 0) throw core::OutputError(path.string() + ": " + std::strerror(errno));
}

// spec → pipeline → files, all staged; the manifest lists what was written (CONTRACT.md).
JobOutcome run_stages(const std::string& spec_path, const fs::path& out_dir, const JobProgress& progress) {
  JobOutcome o{spec_path, out_dir, 0, "", 0, 0};
  const RunSpec spec = parse_run_spec(read_json_input(spec_path));
  fs::create_directories(out_dir);
  pipeline::JobFiles files;
  try {
    files = pipeline::run_job(spec.job, out_dir, progress);
  } catch (const core::InputError& e) {
    throw at_spec_path(e, spec.task_kind);
  }
  const json manifest = manifest_json(files);
  core::AtomicOutput out;
  write_text(out_dir / "report.json", dumped(report_json(files.model.report)) + "\n", out);
  write_text(out_dir / "manifest.json", dumped(manifest) + "\n", out);
  out.commit();
  o.outputs = files.meshes.size();
  o.figures = files.figures.size();
  return o;
}

}  // namespace

JobOutcome run_job(const std::string& spec_path, const fs::path& out_dir, const JobProgress& progress) {
  JobOutcome o;
  try {
    o = run_stages(spec_path, out_dir, progress);
  } catch (const core::InputError& e) {
    o = {spec_path, out_dir, 2, e.what(), 0, 0};
  } catch (const pipeline::InvalidMeshError& e) {
    o = {spec_path, out_dir, 3, e.what(), 0, 0};
  } catch (const std::exception& e) {
    o = {spec_path, out_dir, 1, e.what(), 0, 0};
  }
  if (progress) progress(1.0);
  return o;
}

}  // namespace screwmesh::cli

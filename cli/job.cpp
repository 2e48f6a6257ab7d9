#include "job.h"

#include "model.h"
#include "staging_dir.h"
#include "screwmesh/geom/input_error.h"

namespace screwmesh::cli {

namespace {

// spec → model → files, all staged; the manifest lists what was written (CONTRACT.md).
JobOutcome run_stages(const std::string& spec_path, const std::filesystem::path& out_dir) {
  JobOutcome o{spec_path, out_dir, 0, "", 0, 0};
  const RunSpec spec = parse_run_spec(read_json_input(spec_path));
  const Model model = build_model(spec);
  StagingDir staging(out_dir);
  json manifest = {{"outputs", json::array()}, {"figures", json::array()}};
  staging.write_text("report.json", model.report.dump(2) + "\n");
  staging.write_text("manifest.json", manifest.dump(2) + "\n");
  staging.commit();
  o.outputs = manifest["outputs"].size();
  o.figures = manifest["figures"].size();
  return o;
}

}  // namespace

JobOutcome run_job(const std::string& spec_path, const std::filesystem::path& out_dir) {
  try {
    return run_stages(spec_path, out_dir);
  } catch (const geom::InputError& e) {
    return {spec_path, out_dir, 2, e.what(), 0, 0};
  } catch (const std::exception& e) {
    return {spec_path, out_dir, 1, e.what(), 0, 0};
  }
}

}  // namespace screwmesh::cli

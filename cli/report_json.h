#pragma once
// The job's files in JSON: report.json (the exact numbers) and manifest.json (what was written),
// docs/cli.md "The output folder".
#include "json_io.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::cli {

// report.json: the task kind, scale and description, and the numbers of the task's geometry in
// the same shapes as the subcommands print them ("cylindroid", "synthesis"), with "assembly".
json report_json(const pipeline::Report& r);
// manifest.json: {"outputs": [{path, part, format, triangles, valid}], "figures": [{path, width, height}]}.
json manifest_json(const pipeline::JobFiles& files);

}  // namespace screwmesh::cli

#pragma once
// report.json (docs/cli.md "The output folder"): the exact numbers of a job's typed report.
#include "screwmesh/spec/json_io.h"
#include "screwmesh/pipeline/model.h"

namespace screwmesh::report {

using nlohmann::json;

// report.json: the task kind, scale and description, and the numbers of the task's geometry in
// the same shapes as the subcommands print them ("cylindroid", "synthesis"), with "assembly".
json report_json(const pipeline::Report& r);
// The units of report_json(r)'s numbers, as spec/json_units.h declares them: the cylindroid's
// and the synthesis's from their shapers; "assembly", "print" and "kit" name theirs in their keys.
json report_units(const pipeline::Report& r);

}  // namespace screwmesh::report

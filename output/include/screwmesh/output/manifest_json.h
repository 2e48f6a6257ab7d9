#pragma once
// manifest.json (docs/cli.md "The output folder"): what a job wrote into its folder.
#include <nlohmann/json.hpp>

#include "screwmesh/output/write_job_files.h"

namespace screwmesh::output {

// {"outputs": [{path, part, format, triangles, valid}], "figures": [{path, width, height}]}.
nlohmann::json manifest_json(const JobFiles& files);

}  // namespace screwmesh::output

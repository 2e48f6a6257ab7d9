#pragma once
// The JSON forms of the pipeline's tasks (docs/cli.md, docs/spec.md): each read from its value
// at `path`, with errors naming the JSON path of the first bad field.
#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/pipeline/task.h"

namespace screwmesh::spec {

// [transform ×3]
pipeline::PositionsTask read_positions(const json& j, const std::string& path);
// [displacement ×2]: S12, S13
pipeline::RelativeScrewsTask read_relative_screws(const json& j, const std::string& path);
// {"g1", "v1", "g2", "v2"}, g1 and g2 unit
pipeline::LineDisplacementTask read_line_displacement(const json& j, const std::string& path);
// [screw ×2]
pipeline::ScrewsTask read_screws(const json& j, const std::string& path);

// The task of the kind named `kind` (a name of pipeline::task_kinds()) from its value at path.
pipeline::Task read_task(const std::string& kind, const json& j, const std::string& path);

}  // namespace screwmesh::spec

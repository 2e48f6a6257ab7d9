#pragma once
// RunSpec: the job spec of `screwmesh run` (docs/spec.md) read into the pipeline's typed Job:
// which geometry, which solids, which export formats and which figures. Every choice has a
// default; unknown keys are errors.
#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::spec {

struct RunSpec {
  std::string task_kind;  // the spec's name of job.task's kind
  pipeline::Job job;
};

// Parses and validates a spec (errors name the JSON path, unknown keys get a did-you-mean).
RunSpec parse_run_spec(const json& j);

// The spec path of an error of the pipeline (pipeline::run_job's arguments: "task.g1",
// "task.s13", "figures[2].preset", "scale_mm", …) for a spec whose task is of task_kind: the one
// place where library argument names become JSON paths.
core::InputError at_spec_path(const core::InputError& e, const std::string& task_kind);

}  // namespace screwmesh::spec

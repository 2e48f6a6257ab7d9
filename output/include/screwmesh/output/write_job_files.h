#pragma once
// write_job_files: a job's model and every mesh file and figure of it, written into its folder.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "screwmesh/export/mesh_format.h"
#include "screwmesh/pipeline/job.h"

namespace screwmesh::output {

// A file the job wrote, for the manifest (paths relative to the output folder).
struct MeshOutput {
  std::filesystem::path path;
  std::string part;
  export_::MeshFormat format;
  std::size_t triangles = 0;
  std::string format_label;  // when not empty, the manifest's format instead of format's name ("mjcf")
};
struct FigureOutput {
  std::filesystem::path path;
  int width = 0, height = 0;
};

struct JobFiles {
  pipeline::Model model;
  std::vector<MeshOutput> meshes;
  std::vector<FigureOutput> figures;
};

// The fraction (0…1) of a job's steps done — geometry, export, then each figure.
using JobProgress = std::function<void(double)>;

// Builds the model (pipeline::build_job_model) and writes its files into dir (which must exist):
// every solid checked, then written in every format, and every figure rendered. Throws
// core::InputError naming the argument (build_model's, or "figures[i].preset" /
// "figures[i].frames"), core::InvalidMeshError for a solid that fails the check,
// core::OutputError for a file that cannot be written.
JobFiles write_job_files(const pipeline::Job& job, const std::filesystem::path& dir, const JobProgress& progress = {});

}  // namespace screwmesh::output

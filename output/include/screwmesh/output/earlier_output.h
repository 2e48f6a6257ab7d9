#pragma once
// Earlier output: what a run may replace in its DIR. A run's own output is recognised by the
// manifest.json it wrote (docs/cli.md, "The output folder"): the manifest must have the shape
// screwmesh writes, and every entry of the folder must be one the manifest accounts for; anything
// else is a user's and is in the way.
#include <filesystem>
#include <string>

namespace screwmesh::output {

// What in dir (one run's output folder) is in the way, as "ENTRY: why"; "" when dir is empty or
// holds only an earlier run's output (manifest.json, report.json and the paths the manifest
// lists, with their folders). DIR's lock file and the entry named `own` (the run's staging
// folder, when DIR is judged again at the commit) are not looked at.
std::string single_in_the_way(const std::filesystem::path& dir, const std::filesystem::path& own = {});

// The same for a batch's DIR: every entry must be a folder holding an earlier run's output
// (one spec's folder of an earlier batch).
std::string batch_in_the_way(const std::filesystem::path& dir, const std::filesystem::path& own = {});

}  // namespace screwmesh::output

#pragma once
// Leftovers: the hidden folders a run keeps inside its DIR while it works (OutputFolder), and
// how the next run puts DIR right when a run was killed outright (SIGKILL, power loss).
#include <filesystem>
#include <string>

namespace screwmesh::output {

// The hidden folders of run ID: DIR/<prefix>ID.
inline constexpr const char* kStagingPrefix = ".screwmesh-staging-";
inline constexpr const char* kIncomingPrefix = ".screwmesh-incoming-";
inline constexpr const char* kReplacedPrefix = ".screwmesh-replaced-";

// Finishes or undoes the commit of every killed run whose folders are in dir, by their names
// alone (see OutputFolder), and removes its staging. dir must be locked by the caller: no live
// run owns any of them then. Throws core::OutputError naming what it cannot remove or move.
void recover_leftovers(const std::filesystem::path& dir);

}  // namespace screwmesh::output

#pragma once
// AtomicOutput: files written under temporary names beside their final paths and renamed into
// place together by commit(), so that a failed write leaves neither a partial file nor a stray
// temporary (rename within one directory is atomic on POSIX file systems). The one way every
// module writes a file: meshes (export), PNGs (raytrace), report.json and manifest.json (cli).
// The run's output folder (output/include/screwmesh/output/output_folder.h) then moves the staged files into place as a whole.
#include <filesystem>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "screwmesh/core/error.h"  // commit() throws OutputError

namespace screwmesh::core {

class AtomicOutput {
 public:
  AtomicOutput() = default;
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  // Without commit(), every temporary is removed.
  ~AtomicOutput();

  // A fresh temporary path in final_path's directory (".NAME.tmp-PID-N"), renamed to final_path
  // on commit(). Asking twice for the same final path gives the same temporary. Any thread.
  std::filesystem::path temporary_for(const std::filesystem::path& final_path);

  // Renames every temporary onto its final path, in the order they were asked for. When one
  // rename fails it removes the temporaries and the files this commit already put in place,
  // then throws OutputError naming the path.
  void commit();

 private:
  void discard() noexcept;
  std::mutex mutex_;  // writers in parallel ask for temporaries (write_part_files)
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // (temporary, final)
  bool committed_ = false;
};

}  // namespace screwmesh::core

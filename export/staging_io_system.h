#pragma once
// StagingIOSystem: the file system an assimp writer sees. Every file it opens for writing goes
// to its temporary name (AtomicOutput), and every write, flush and close of it is checked, since
// assimp's writers ignore what fwrite and fclose return (issue 19: a full disk or the file size
// limit left a truncated OBJ that counted as written).
#include <string>

#include <assimp/DefaultIOSystem.h>

#include "screwmesh/core/atomic_output.h"

namespace screwmesh::export_ {

class StagingIOSystem : public Assimp::DefaultIOSystem {
 public:
  // out: where temporaries come from; failure: set to the first failed call's reason (it must
  // outlive the exporter's streams, which close inside Export).
  StagingIOSystem(core::AtomicOutput& out, std::string& failure) : out_(out), failure_(failure) {}
  // Reading goes to assimp's own stream; writing to a checked stream on the temporary.
  Assimp::IOStream* Open(const char* file, const char* mode) override;

 private:
  core::AtomicOutput& out_;
  std::string& failure_;
};

}  // namespace screwmesh::export_

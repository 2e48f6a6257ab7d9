#pragma once
// The folder names of a batch: one per spec, distinct, each a plain name that stays inside DIR.
#include <string>
#include <vector>

namespace screwmesh::output {

// One folder name per spec (same order): the spec file's stem ("stdin" for "-") with every byte
// but [A-Za-z0-9_-] and inner dots (neither first nor last) turned into '_', never empty, never starting with '.', at
// most 64 bytes; a stem met again gets the first free "-2", "-3", … that no other spec's own name
// takes, so that `a/x.json b/x.json x-2.json` → x, x-3, x-2.
std::vector<std::string> batch_folders(const std::vector<std::string>& specs);

}  // namespace screwmesh::output

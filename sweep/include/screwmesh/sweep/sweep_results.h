#pragma once
// What is done with a sweep's results (docs/sweeps.md): the shards' files merged into the one
// file an unsharded run writes, and the summary of a results file.
#include <iosfwd>
#include <string>
#include <vector>

#include "screwmesh/spec/json_io.h"

namespace screwmesh::sweep {

using nlohmann::json;

// The result lines of the files at paths merged into out by their "line", as one unsharded run
// orders them (each file must be in that order, as a sweep writes it); a line in two files must
// be the same bytes in both (it is written once). Streams: one line of each file in memory.
// Throws core::InputError naming the file ("RESULTS[i]") that is out of order, unreadable or in
// conflict with another.
void merge_sweep_results(const std::vector<std::string>& paths, std::ostream& out);

// The summary of results (the lines of a results file): counts (results, errors, by "what"),
// the fraction of designed tasks that turn fully, of printed ones free to print, and the
// distribution of the least clearances (min, mean, max, a histogram of 0.1 mm bins); with
// "seconds" in the results, their total and mean. Bounded memory.
json sweep_summary(std::istream& results);

}  // namespace screwmesh::sweep

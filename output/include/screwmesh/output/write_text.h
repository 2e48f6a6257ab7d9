#pragma once
// write_text: one text file of the run (report.json, manifest.json, report.html, …) staged
// through a core::AtomicOutput, checked written to the last byte.
#include <filesystem>
#include <string>

#include "screwmesh/core/atomic_output.h"

namespace screwmesh::output {

// Writes text to path through `out` (nothing appears until out.commit()); every byte written,
// flushed and closed before it counts: a full disk or the file size limit is a core::OutputError
// naming the file.
void write_text(const std::filesystem::path& path, const std::string& text, core::AtomicOutput& out);

}  // namespace screwmesh::output

#include "screwmesh/output/write_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace screwmesh::output {

void write_text(const std::filesystem::path& path, const std::string& text, core::AtomicOutput& out) {
  const std::filesystem::path tmp = out.temporary_for(path);
  std::unique_ptr<std::FILE, decltype(&std::fclose)> f(std::fopen(tmp.c_str(), "wb"), &std::fclose);
  if (!f || std::fwrite(text.data(), 1, text.size(), f.get()) != text.size() || std::fflush(f.get()) != 0)
    throw core::OutputError(path.string() + ": " + std::strerror(errno));
  if (std::fclose(f.release()) != 0) throw core::OutputError(path.string() + ": " + std::strerror(errno));
}

}  // namespace screwmesh::output

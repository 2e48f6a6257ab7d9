#pragma once
// Private to screwmesh_export: one entry of a zip archive in memory, inflated under a byte budget.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

struct zip;

namespace screwmesh::export_ {

// A zip archive opened (read-only, by libzip) over bytes that outlive it.
class ZipInMemory {
 public:
  // Throws core::InputError(where, why) when bytes are not a zip archive.
  ZipInMemory(std::string_view bytes, const std::string& where);
  ~ZipInMemory();
  ZipInMemory(const ZipInMemory&) = delete;
  ZipInMemory& operator=(const ZipInMemory&) = delete;

  // The inflated bytes of entry `name` (case-insensitive), nullopt when there is none; budget (bytes
  // still allowed) is decreased by them. Throws core::InputError(where, why) when the entry's
  // declared size or its inflating bytes pass the budget (nothing beyond budget + 64 KiB is
  // held), or the entry cannot be read (encrypted, corrupt, CRC mismatch).
  std::optional<std::string> read(const std::string& name, std::uint64_t& budget);

 private:
  struct zip* archive_ = nullptr;
  std::string where_;
};

}  // namespace screwmesh::export_

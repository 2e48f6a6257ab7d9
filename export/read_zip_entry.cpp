#include "read_zip_entry.h"

#include <array>

#include <zip.h>

#include "screwmesh/core/error.h"

namespace screwmesh::export_ {
namespace {

std::string over_budget(const std::string& name, std::uint64_t budget) {
  return "3MF entry '" + name + "' inflates to more than the " + std::to_string(budget) +
         " bytes left of the reading limit";
}

}  // namespace

ZipInMemory::ZipInMemory(std::string_view bytes, const std::string& where) : where_(where) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (source) archive_ = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  if (!archive_) {
    if (source) zip_source_free(source);
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw core::InputError(where, "not a readable 3MF (zip) package: " + why);
  }
  zip_error_fini(&error);
}

ZipInMemory::~ZipInMemory() { zip_discard(archive_); }

std::optional<std::string> ZipInMemory::read(const std::string& name, std::uint64_t& budget) {
  const zip_int64_t index = zip_name_locate(archive_, name.c_str(), ZIP_FL_NOCASE);
  if (index < 0) return std::nullopt;
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(archive_, zip_uint64_t(index), 0, &st) == 0 && (st.valid & ZIP_STAT_SIZE) && st.size > budget)
    throw core::InputError(where_, over_budget(name, budget) + " (it declares " + std::to_string(st.size) + ")");
  std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(zip_fopen_index(archive_, zip_uint64_t(index), 0), &zip_fclose);
  if (!file) throw core::InputError(where_, "3MF entry '" + name + "' cannot be read: " + zip_strerror(archive_));
  std::string text;
  std::array<char, 1 << 16> buffer;
  for (zip_int64_t got; (got = zip_fread(file.get(), buffer.data(), buffer.size())) != 0;) {
    if (got < 0) throw core::InputError(where_, "3MF entry '" + name + "' is corrupt: " + zip_file_strerror(file.get()));
    if (std::uint64_t(got) > budget - text.size()) throw core::InputError(where_, over_budget(name, budget));
    text.append(buffer.data(), std::size_t(got));
  }
  budget -= text.size();
  return text;
}

}  // namespace screwmesh::export_

#include "write_stl_binary.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "screwmesh/core/error.h"
#include "stored_mesh.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

static_assert(std::endian::native == std::endian::little, "binary STL is little-endian: add byte swapping");
static_assert(sizeof(float) == 4);

constexpr std::size_t kRecord = 50;        // 12 floats + a 2-byte attribute word
constexpr std::size_t kChunkFacets = 20000;  // 1 MB a write: fewer, larger writes cost the kernel less
static_assert(kChunkFacets >= StoredBatch::kCapacity);

using File = std::unique_ptr<std::FILE, decltype(&std::fclose)>;

[[noreturn]] void fail(const std::filesystem::path& shown, int error) {
  throw core::OutputError(shown.string() + ": " + std::strerror(error));
}

// The header: any text but one starting with "solid", which readers take for ASCII STL.
std::array<char, 80> header() {
  std::array<char, 80> h{};
  constexpr std::string_view text = "binary STL, millimetres, written by screwmesh";
  std::memcpy(h.data(), text.data(), text.size());
  return h;
}

// The records of a batch at `out`: unit normal, corners, attribute 0.
void put_facets(const StoredBatch& b, char* out) {
  float ux[StoredBatch::kCapacity], uy[StoredBatch::kCapacity], uz[StoredBatch::kCapacity];
  for (std::size_t k = 0; k < b.size; ++k) {  // vectorised (the build lets sqrt skip errno here)
    // One division, not three: the rounding to float hides the product's last-bit error.
    const double inv = 1.0 / std::sqrt(b.nx[k] * b.nx[k] + b.ny[k] * b.ny[k] + b.nz[k] * b.nz[k]);
    ux[k] = float(b.nx[k] * inv);
    uy[k] = float(b.ny[k] * inv);
    uz[k] = float(b.nz[k] * inv);
  }
  for (std::size_t k = 0; k < b.size; ++k) {
    char* record = out + kRecord * k;
    const float normal[3] = {ux[k], uy[k], uz[k]};
    std::memcpy(record, normal, 12);
    for (int c = 0; c < 3; ++c) std::memcpy(record + 12 * (c + 1), b.corner[c][k]->data(), 12);
    std::memset(record + 48, 0, 2);
  }
}

// The chunk buffer, kept per thread: fresh memory of this size costs a page fault per 4 KB on
// every call, more than the records' arithmetic.
std::vector<char>& chunk_buffer() {
  thread_local std::vector<char> buffer(kChunkFacets * kRecord);
  return buffer;
}

}  // namespace

std::size_t write_stl_binary(std::span<const core::Part> parts, const std::filesystem::path& file,
                             const std::filesystem::path& shown) {
  std::size_t triangles = 0;
  for (const core::Part& p : parts) triangles += p.mesh.triangle_count();
  if (triangles > std::numeric_limits<std::uint32_t>::max())
    throw core::OutputError(shown.string() + ": " + std::to_string(triangles) + " facets do not fit a binary STL");

  File out(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!out) fail(shown, errno);
  const auto h = header();
  auto count = std::uint32_t(triangles);  // rewritten at the end if triangles were dropped
  if (std::fwrite(h.data(), 1, h.size(), out.get()) != h.size() || std::fwrite(&count, 4, 1, out.get()) != 1)
    fail(shown, errno);

  std::vector<char>& chunk = chunk_buffer();
  std::size_t facets = 0, in_chunk = 0;
  auto flush = [&] {
    if (std::fwrite(chunk.data(), kRecord, in_chunk, out.get()) != in_chunk) fail(shown, errno);
    in_chunk = 0;
  };
  for (const core::Part& part : parts) {
    const std::size_t before = facets;
    for_each_stored_batch(StoredMesh(part.mesh, part.name), [&](const StoredBatch& batch) {
      if (in_chunk + batch.size > kChunkFacets) flush();
      put_facets(batch, chunk.data() + kRecord * in_chunk);
      in_chunk += batch.size;
      facets += batch.size;
    });
    if (facets == before) throw core::OutputError("part '" + part.name + "': no triangle to write");
  }
  flush();
  if (facets != count) {
    count = std::uint32_t(facets);
    if (std::fseek(out.get(), 80, SEEK_SET) != 0 || std::fwrite(&count, 4, 1, out.get()) != 1) fail(shown, errno);
  }
  if (std::fclose(out.release()) != 0) fail(shown, errno);
  return facets;
}

}  // namespace screwmesh::export_

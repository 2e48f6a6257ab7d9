#include "content_uuid.h"

#include <array>
#include <cstdint>
#include <cstdio>

namespace screwmesh::export_ {
namespace {

// splitmix64's finaliser: every input bit reaches every output bit.
std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// FNV-1a over the bytes from two bases, mixed into two independent 64-bit halves.
std::array<std::uint64_t, 2> hash128(std::string_view s) {
  std::uint64_t a = 0xcbf29ce484222325ULL, b = 0x84222325cbf29ce4ULL;
  for (const char c : s) {
    a = (a ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    b = (b ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    b = (b << 7) | (b >> 57);
  }
  const std::uint64_t hi = mix(a ^ mix(s.size())), lo = mix(b + hi);
  return {hi, lo};
}

}  // namespace

std::string content_uuid(std::string_view content) {
  auto [hi, lo] = hash128(content);
  hi = (hi & ~0xF000ULL) | 0x8000ULL;                            // version 8
  lo = (lo & ~(0xC000ULL << 48)) | (0x8000ULL << 48);            // variant 10
  char text[37];
  std::snprintf(text, sizeof text, "%08x-%04x-%04x-%04x-%012llx", unsigned(hi >> 32), unsigned((hi >> 16) & 0xFFFF),
                unsigned(hi & 0xFFFF), unsigned(lo >> 48), static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFULL));
  return text;
}

}  // namespace screwmesh::export_

#include "weld_vertices.h"

#include <bit>
#include <unordered_map>
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {
namespace {

struct Key {
  double x, y, z;
  bool operator==(const Key&) const = default;  // −0 == +0
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    auto bits = [](double d) { return std::bit_cast<std::uint64_t>(d == 0 ? 0.0 : d); };
    std::uint64_t h = bits(k.x) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29)) + bits(k.y) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 31)) + bits(k.z) * 0x94D049BB133111EBull;
    return std::size_t(h ^ (h >> 32));
  }
};

}  // namespace

core::TriangleMesh weld_vertices(const core::TriangleMesh& mesh) {
  core::TriangleMesh out;
  out.triangles.reserve(mesh.triangles.size());
  std::unordered_map<Key, std::uint32_t, KeyHash> index;
  std::vector<std::uint32_t> mapped(mesh.vertices.size(), ~std::uint32_t(0));
  for (const auto& t : mesh.triangles) {
    std::array<std::uint32_t, 3> w;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& m = mapped[t[k]];
      if (m == ~std::uint32_t(0)) {
        const geom::Vec3& v = mesh.vertices[t[k]];
        const auto [it, fresh] = index.try_emplace(Key{v.x(), v.y(), v.z()}, std::uint32_t(out.vertices.size()));
        if (fresh) out.vertices.push_back(v);
        m = it->second;
      }
      w[k] = m;
    }
    out.triangles.push_back(w);
  }
  return out;
}

}  // namespace screwmesh::export_

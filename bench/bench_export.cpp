// Binary STL export throughput (export_::write_mesh: degenerate check, facet normals, float rounding,
// the records written to a temporary, rename) against the floor: fwrite of the same 50-byte facet
// records, already built, to a file in the same directory. Report the ratio of the two times.
//   build/bin/screwmesh_bench --benchmark_filter=Export --benchmark_min_time=1
// SCREWMESH_BENCH_DIR picks the directory (default: the system temporary directory).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>

#include "../tests/export/closed_solids.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace {

using screwmesh::core::Part;
using screwmesh::geom::Vec3;

std::filesystem::path bench_dir() {
  const char* d = std::getenv("SCREWMESH_BENCH_DIR");
  return d ? std::filesystem::path(d) : std::filesystem::temp_directory_path();
}

// A torus of 2·nu·nv triangles: nu = 500, nv = 200 gives 200k.
Part bench_part(int nu, int nv) { return {"torus", screwmesh::test::torus(40.0, 9.0, Vec3::Zero(), nu, nv), Vec3(0.5, 0.5, 0.5)}; }

// The 50-byte records of a binary STL body: normal, three corners (float32), attribute (uint16).
std::vector<char> stl_records(const Part& part) {
  std::vector<char> out(50 * part.mesh.triangle_count());
  char* p = out.data();
  for (const auto& t : part.mesh.triangles) {
    const Vec3 &a = part.mesh.vertices[t[0]], &b = part.mesh.vertices[t[1]], &c = part.mesh.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    float f[12];
    for (int k = 0; k < 3; ++k) {
      f[k] = float(n[k]);
      f[3 + k] = float(a[k]);
      f[6 + k] = float(b[k]);
      f[9 + k] = float(c[k]);
    }
    std::memcpy(p, f, 48);
    std::memset(p + 48, 0, 2);
    p += 50;
  }
  return out;
}

void BM_ExportStlBinary(benchmark::State& state) {
  const Part part = bench_part(int(state.range(0)), 200);
  const auto path = bench_dir() / "screwmesh-bench-export.stl";
  for (auto _ : state) screwmesh::export_::write_mesh(std::span(&part, 1), path, screwmesh::export_::MeshFormat::stl_binary);
  state.SetItemsProcessed(state.iterations() * std::int64_t(part.mesh.triangle_count()));
  state.SetBytesProcessed(state.iterations() * std::int64_t(84 + 50 * part.mesh.triangle_count()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ExportStlBinary)->Arg(50)->Arg(500)->Unit(benchmark::kMillisecond);

// The floor: the body's records, header and count written with fwrite to `path`.
void write_plain(const std::filesystem::path& path, const std::vector<char>& body, std::uint32_t facets) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  char header[80] = {};
  std::fwrite(header, 1, 80, f);
  std::fwrite(&facets, 4, 1, f);
  std::fwrite(body.data(), 1, body.size(), f);
  std::fclose(f);
}

void BM_ExportStlPlainFwrite(benchmark::State& state) {
  const Part part = bench_part(int(state.range(0)), 200);
  const std::vector<char> body = stl_records(part);
  const auto path = bench_dir() / "screwmesh-bench-fwrite.stl";
  for (auto _ : state) write_plain(path, body, std::uint32_t(part.mesh.triangle_count()));
  state.SetItemsProcessed(state.iterations() * std::int64_t(part.mesh.triangle_count()));
  state.SetBytesProcessed(state.iterations() * std::int64_t(84 + body.size()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ExportStlPlainFwrite)->Arg(50)->Arg(500)->Unit(benchmark::kMillisecond);

// The floor of an atomic write: the same fwrite to a temporary name, then rename over the file,
// as write_mesh does. The difference from PlainFwrite is what the file system charges for
// replacing a file by rename; the difference from ExportStlBinary is the writer's own work.
void BM_ExportStlPlainFwriteRenamed(benchmark::State& state) {
  const Part part = bench_part(int(state.range(0)), 200);
  const std::vector<char> body = stl_records(part);
  const auto path = bench_dir() / "screwmesh-bench-renamed.stl";
  const auto temporary = bench_dir() / ".screwmesh-bench-renamed.stl.tmp";
  for (auto _ : state) {
    write_plain(temporary, body, std::uint32_t(part.mesh.triangle_count()));
    std::filesystem::rename(temporary, path);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(part.mesh.triangle_count()));
  state.SetBytesProcessed(state.iterations() * std::int64_t(84 + body.size()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ExportStlPlainFwriteRenamed)->Arg(50)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace

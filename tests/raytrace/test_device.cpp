// The Embree device: the instruction set it is pinned to, the packet width it traces natively,
// and SCREWMESH_EMBREE_CONFIG (docs/cli.md) honoured by the process device.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "screwmesh/core/error.h"
#include "screwmesh/raytrace/device.h"

namespace {

using namespace screwmesh::raytrace;

// The CPU's feature flags as the kernel reports them: an oracle independent of the compiler's
// __builtin_cpu_supports, which Device uses.
std::set<std::string> proc_cpu_flags() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("flags", 0) == 0) {
      std::istringstream words(line.substr(line.find(':') + 1));
      std::set<std::string> flags;
      for (std::string w; words >> w;) flags.insert(w);
      return flags;
    }
  return {};
}

bool proc_has(const std::string& isa) {
  const auto f = proc_cpu_flags();
  if (isa == "sse4.2") return f.count("sse4_2");
  if (isa == "avx") return f.count("avx");
  if (isa == "avx2") return f.count("avx2") && f.count("fma");
  return f.count("avx512f") && f.count("avx512dq") && f.count("avx512cd") && f.count("avx512bw") &&
         f.count("avx512vl");
}

// Embree's native widths: 4 lanes from SSE, 8 from AVX, 16 from AVX-512.
int width_of(const std::string& isa) { return isa == "avx512" ? 16 : isa == "sse4.2" ? 4 : 8; }

// The ISA Embree takes unpinned: the widest set the CPU has.
std::string widest_isa() {
  return proc_has("avx512") ? "avx512" : proc_has("avx2") ? "avx2" : proc_has("avx") ? "avx" : proc_has("sse4.2") ? "sse4.2" : "sse2";
}

TEST(Device, CpuIsasAreWhatTheKernelReports) {
  const auto isas = cpu_isas();
  for (const char* isa : {"sse4.2", "avx", "avx2", "avx512"}) {
    const bool listed = std::find(isas.begin(), isas.end(), isa) != isas.end();
    EXPECT_EQ(listed, proc_has(isa)) << isa;
    EXPECT_EQ(cpu_has_isa(isa), proc_has(isa)) << isa;
  }
  EXPECT_FALSE(cpu_has_isa("avx9"));
}

TEST(Device, EachPinnedIsaTracesItsNativeWidth) {
  for (const std::string& isa : cpu_isas()) {
    const Device d("isa=" + isa);
    EXPECT_EQ(d.packet_width(), width_of(isa)) << isa;
    EXPECT_EQ(d.config(), "verbose=0,isa=" + isa);
    EXPECT_EQ(d.isa(), isa);  // the shading's instruction set follows the pin
  }
}

// Unpinned, Embree takes the widest set the CPU has, and isa() names it.
TEST(Device, UnpinnedDeviceNamesTheWidestIsa) {
  const Device d("");
  const std::string widest = widest_isa();
  EXPECT_EQ(d.isa(), widest);
  EXPECT_EQ(d.packet_width(), width_of(widest == "sse2" ? "sse4.2" : widest));
}

TEST(Device, UnknownOrAbsentIsaIsRefusedNamingTheSource) {
  try {
    Device("verbose=0, isa = avx9", "SCREWMESH_EMBREE_CONFIG");
    FAIL() << "isa=avx9 accepted";
  } catch (const screwmesh::core::InputError& e) {
    EXPECT_EQ(e.field_path, "SCREWMESH_EMBREE_CONFIG");
    EXPECT_NE(e.reason.find("\"avx9\""), std::string::npos) << e.what();
  }
  for (const char* isa : {"sse4.2", "avx", "avx2", "avx512"}) {
    if (!proc_has(isa)) {
      EXPECT_THROW(Device(std::string("isa=") + isa), screwmesh::core::InputError) << isa;
    }
  }
}

// Under the per-ISA ctests (tests/run_with_isa.sh) the variable pins the ISA, and the process
// device runs in that one, not merely at its width (avx and avx2 both trace 8 lanes); without it
// the device takes the widest the CPU has.
TEST(Device, ProcessDeviceHonoursTheEnvironment) {
  const char* env = std::getenv("SCREWMESH_EMBREE_CONFIG");
  const std::string extra = env ? env : "";
  const Device& d = Device::process();
  EXPECT_EQ(d.config(), extra.empty() ? "verbose=0" : "verbose=0," + extra);
  const std::string prefix = "isa=";
  if (extra.rfind(prefix, 0) == 0 && extra.find(',') == std::string::npos) {
    EXPECT_EQ(d.isa(), extra.substr(prefix.size()));
    EXPECT_EQ(d.packet_width(), width_of(extra.substr(prefix.size())));
  } else if (extra.empty()) {
    EXPECT_EQ(d.isa(), widest_isa());
    EXPECT_EQ(d.packet_width(), proc_has("avx512") ? 16 : proc_has("avx") ? 8 : 4);
  }
}

}  // namespace

#pragma once
// Device: the Embree device a scene is built on — the instruction set (ISA) its kernels use,
// and so the widest ray packet it traces natively. The process device appends the contract's
// SCREWMESH_EMBREE_CONFIG to its configuration, so that every ISA path can be pinned and tested
// on one machine (e.g. SCREWMESH_EMBREE_CONFIG=isa=sse4.2 on an AVX-512 CPU).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace screwmesh::raytrace {

class Device {
 public:
  // The process's device, made on first use: "verbose=0" with SCREWMESH_EMBREE_CONFIG appended.
  // No "threads=" by default: that would cap TBB for the whole process (docs/dependencies.md).
  // Throws InputError("SCREWMESH_EMBREE_CONFIG", …) as Device(config, source) does.
  static const Device& process();

  // A device with `config` (Embree's "key=value,…" syntax, e.g. "isa=avx2") appended to the
  // defaults. Throws InputError(source, …) when `isa=` names an instruction set this CPU lacks
  // (Embree would run it and die of an illegal instruction) or one Embree does not know, and
  // when Embree refuses the configuration.
  explicit Device(const std::string& config, const std::string& source = "device config");

  // 16, 8 or 4: the widest packet the device traces natively (Embree's
  // RTC_DEVICE_PROPERTY_NATIVE_RAY{16,8,4}_SUPPORTED); 4 where none is native.
  int packet_width() const;
  // The whole configuration string Embree was given.
  const std::string& config() const;
  // The instruction set Embree's kernels run in, one of sse2, sse4.2, avx, avx2, avx512: the
  // one `isa=` names, else the widest this CPU executes (as Embree chooses). The renderer's
  // shading runs in the same one.
  const std::string& isa() const;

  struct Impl;  // the Embree handle (raytrace/scene_data.h)
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// The instruction sets among sse4.2, avx, avx2 and avx512 that this CPU executes, narrowest
// first.
std::vector<std::string> cpu_isas();
// Whether this CPU executes `isa`, one of sse2, sse4.2, avx, avx2, avx512 (false for others).
bool cpu_has_isa(std::string_view isa);

}  // namespace screwmesh::raytrace

// Device: an Embree device from a configuration, checked against the CPU.
#include "screwmesh/raytrace/device.h"

#include <cstdlib>

#include "scene_data.h"
#include "screwmesh/core/error.h"

namespace screwmesh::raytrace {

namespace {

// The ISA names Embree 3.13 reads after "isa=", and what this CPU must execute for each. Embree
// takes "isa=" as an order, not a cap, so a name beyond the CPU would run and crash.
bool cpu_executes(std::string_view isa) {
  __builtin_cpu_init();
  if (isa == "sse2") return __builtin_cpu_supports("sse2");
  if (isa == "sse4.2") return __builtin_cpu_supports("sse4.2");
  if (isa == "avx") return __builtin_cpu_supports("avx");
  if (isa == "avx2") return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (isa == "avx512" || isa == "avx512skx")
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512vl");
  return false;
}

bool known_isa(std::string_view isa) {
  for (std::string_view k : {"sse2", "sse4.2", "avx", "avx2", "avx512", "avx512skx"})
    if (isa == k) return true;
  return false;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// Refuses an "isa=" this CPU cannot execute or Embree does not know; returns the last one
// given ("" for none).
std::string check_isa(const std::string& config, const std::string& source) {
  std::string pinned;
  std::string_view rest = config;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trimmed(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || trimmed(item.substr(0, eq)) != "isa") continue;
    const std::string isa(trimmed(item.substr(eq + 1)));
    if (!known_isa(isa))
      throw core::InputError(source, "isa \"" + isa + "\" is not one of sse2, sse4.2, avx, avx2, avx512");
    if (!cpu_executes(isa))
      throw core::InputError(source, "isa " + isa + ": this CPU does not execute it");
    pinned = isa;
  }
  return pinned;
}

// The instruction set of a device not pinned to one: Embree takes the widest it has that the
// CPU executes, and the native packet width tells them apart but for 8 (AVX or AVX2).
std::string widest_isa(int packet_width) {
  if (packet_width == 16) return "avx512";
  if (packet_width == 8) return cpu_executes("avx2") ? "avx2" : "avx";
  return cpu_executes("sse4.2") ? "sse4.2" : "sse2";
}

int native_packet_width(RTCDevice d) {
  if (rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
  if (rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
  return 4;
}

}  // namespace

Device::Impl::~Impl() {
  if (handle) rtcReleaseDevice(handle);
}

Device::Device(const std::string& config, const std::string& source) {
  const std::string pinned = check_isa(config, source);
  auto impl = std::make_shared<Impl>();
  impl->config = config.empty() ? "verbose=0" : "verbose=0," + config;
  impl->handle = rtcNewDevice(impl->config.c_str());
  if (!impl->handle)
    throw core::InputError(source, "Embree refused the configuration \"" + config + "\" (error " +
                                       std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  impl->packet_width = native_packet_width(impl->handle);
  impl->isa = pinned == "avx512skx" ? "avx512" : pinned.empty() ? widest_isa(impl->packet_width) : pinned;
  impl_ = std::move(impl);
}

const Device& Device::process() {
  static const Device device = [] {
    const char* extra = std::getenv("SCREWMESH_EMBREE_CONFIG");
    return Device(extra ? extra : "", "SCREWMESH_EMBREE_CONFIG");
  }();
  return device;
}

int Device::packet_width() const { return impl_->packet_width; }
const std::string& Device::config() const { return impl_->config; }
const std::string& Device::isa() const { return impl_->isa; }

std::vector<std::string> cpu_isas() {
  std::vector<std::string> out;
  for (const char* isa : {"sse4.2", "avx", "avx2", "avx512"})
    if (cpu_executes(isa)) out.emplace_back(isa);
  return out;
}

bool cpu_has_isa(std::string_view isa) { return known_isa(isa) && cpu_executes(isa); }

}  // namespace screwmesh::raytrace

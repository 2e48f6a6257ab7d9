// libFuzzer target for the JSON input readers: the first byte picks a reader ('w' screw, 'c' cylindroid,
// anything else the run spec), the rest is the JSON text. Every input must either succeed or throw
// InputError (exit 2); any other exception, crash, hang or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/spec/run_spec.h"
#include "screwmesh/spec/cylindroid_json.h"
#include "screwmesh/spec/screw_json.h"

namespace {

using screwmesh::spec::json;

using Reader = void (*)(const json&);

void read_spec(const json& j) { (void)screwmesh::spec::parse_run_spec(j); }
void read_screw(const json& j) { (void)screwmesh::spec::compute_screw(j); }
void read_cylindroid(const json& j) { (void)screwmesh::spec::compute_cylindroid(j); }

Reader pick(std::uint8_t selector) {
  switch (selector) {
    case 'w': return read_screw;
    case 'c': return read_cylindroid;
    default: return read_spec;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Reader reader = pick(data[0]);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    reader(screwmesh::spec::parse_json(text, "<fuzz>"));
  } catch (const screwmesh::core::InputError&) {
  }
  return 0;
}

// compute_cylindroid: one input form per source of the cylindroid (docs/cli.md, "cylindroid").
// The dispatch is by the key that names the source; each form checks its own keys and writes its
// own output.
#include <array>

#include "screwmesh/spec/cylindroid_json.h"

namespace screwmesh::spec {

namespace {
struct CylindroidSource {
  const char* key;                 // the top-level key that selects this input form
  json (*compute)(const json& in);
};
constexpr CylindroidSource kSources[] = {
    {"line_displacement", compute_cylindroid_of_line_displacement},
    {"screws", compute_cylindroid_of_screws},
};
}  // namespace

json compute_cylindroid(const json& in) {
  if (!in.is_object()) throw core::InputError("input", "expected a JSON object");
  std::array<const char*, std::size(kSources)> keys{};
  std::string names;
  const CylindroidSource* found = nullptr;
  for (std::size_t i = 0; i < std::size(kSources); ++i) {
    keys[i] = kSources[i].key;
    names += std::string(i ? " or " : "") + "\"" + keys[i] + "\"";
    if (!in.contains(keys[i])) continue;
    if (found) throw core::InputError(keys[i], "give one of " + names + ", not both");
    found = &kSources[i];
  }
  if (found) return found->compute(in);
  // No key names a source. A misspelt one gets its did-you-mean, as check_keys gives it to the
  // first unknown key (here the first key); any other key is the form's business.
  if (!in.empty()) {
    const std::string& first = in.begin().key();
    if (!nearest_name(first, keys).empty()) throw unknown_key("", first, keys);
  }
  throw core::InputError("input", "missing: give " + names);
}

}  // namespace screwmesh::spec

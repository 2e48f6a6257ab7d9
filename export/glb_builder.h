#pragma once
// Private to screwmesh_export: the pieces every glTF binary screwmesh writes is made of — JSON
// numbers and strings, the BIN chunk with its buffer views and accessors, a part's primitive and
// material, and the glb container — shared by write_glb (mesh files) and write_motion_glb (the
// linkage's animation), so that a part is stored the same way in both.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

constexpr double kGlbMetresPerMillimetre = 1e-3;
// glTF's numbers for buffer-view targets and accessor component types.
constexpr int kGlbArrayBuffer = 34962, kGlbElementArrayBuffer = 34963;
constexpr int kGlbFloat = 5126, kGlbUnsignedShort = 5123, kGlbUnsignedInt = 5125;

// A JSON number that parses back to exactly x (shortest round-trip form).
std::string glb_number(double x);

// A JSON string literal; UTF-8 passes through, quotes, backslashes and control characters escaped.
std::string glb_quoted(const std::string& s);

// A JSON array of n numbers, each in shortest round-trip form.
std::string glb_numbers(const float* values, std::size_t n);

// The binary chunk and the JSON arrays that describe it.
class GlbBuffers {
 public:
  // Appends bytes as one buffer view (4-byte aligned, as every accessor here needs); its index.
  // target 0 leaves the view without a target (animation data: glTF names targets only for
  // vertex attributes and indices).
  int view(const void* data, std::size_t size, int target);
  // One accessor over a whole view; `extra` holds further members (",\"min\":...").
  int accessor(int view, int component, std::size_t count, const char* type, const std::string& extra = "");
  const std::string& bin() const { return bin_; }
  // "buffers", "bufferViews" and "accessors", as members of the glTF object.
  std::string json_members() const;
  // A JSON array of already-serialised items.
  static std::string list(const std::vector<std::string>& items);

 private:
  std::string bin_;
  std::vector<std::string> views_, accessors_;
};

// The primitive of one mesh (millimetres): POSITION in metres, as floats, with the bounds glTF
// requires, and indices (16-bit when they fit), one vertex per position, no NORMAL (readers then
// compute the facets' own flat normals, and a solid stays closed as stored); its JSON.
std::string glb_primitive(const core::TriangleMesh& mesh, int material, GlbBuffers& b);

// A part's material: its colour as the base colour of a dielectric (glTF's default metallic
// factor is 1); its JSON.
std::string glb_material(const core::Part& part);

// Writes the glb container — header, JSON chunk (padded with spaces), BIN chunk — to `file`.
// Throws ExportError on a file over 4 GiB or an I/O failure (messages name `shown`).
void write_glb_container(std::string json, const std::string& bin, const std::filesystem::path& file,
                         const std::filesystem::path& shown);

}  // namespace screwmesh::export_

#pragma once
// Private to screwmesh_export: the pieces every glTF binary screwmesh writes is made of — its
// JSON text, the BIN chunk with its buffer views and accessors, a part's primitive and material,
// the document (asset, scene, root node) and the glb container — shared by write_glb (mesh files)
// and write_motion_glb (the linkage's animation), so that both store a part and the scene alike.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "screwmesh/core/part.h"

namespace screwmesh::export_ {

constexpr double kGlbMetresPerMillimetre = 1e-3;
// glTF's numbers for buffer-view targets and accessor component types.
constexpr int kGlbArrayBuffer = 34962, kGlbElementArrayBuffer = 34963;
constexpr int kGlbFloat = 5126, kGlbUnsignedShort = 5123, kGlbUnsignedInt = 5125;

// The glTF JSON of a glb, built as a JSON tree whose members keep their insertion order.
using GlbJson = nlohmann::ordered_json;

// The text of a glb's JSON: members in insertion order, no white space, every number in its
// shortest round-trip form (std::to_chars: "1", "0.5", "1e-05", where nlohmann's dump writes
// "1.0" and "0.0001"), control characters in strings as \u00XX. Written here, not by
// nlohmann's dump, so that the same parts give the same bytes as every earlier release.
std::string glb_dump(const GlbJson& j);

// The binary chunk and the JSON arrays that describe it.
class GlbBuffers {
 public:
  // Appends bytes as one buffer view (4-byte aligned, as every accessor here needs); its index.
  // target 0 leaves the view without a target (animation data: glTF names targets only for
  // vertex attributes and indices).
  int view(const void* data, std::size_t size, int target);
  // One accessor over a whole view; `extra` holds further members ("min", "max").
  int accessor(int view, int component, std::size_t count, const char* type, const GlbJson& extra = GlbJson::object());
  const std::string& bin() const { return bin_; }
  // Appends "buffers", "bufferViews" and "accessors" to the glTF object.
  void add_members(GlbJson& gltf) const;

 private:
  std::string bin_;
  GlbJson views_ = GlbJson::array(), accessors_ = GlbJson::array();
};

// The primitive of one mesh (millimetres): POSITION in metres, as floats, with the bounds glTF
// requires, and indices (16-bit when they fit), one vertex per position, no NORMAL (readers then
// compute the facets' own flat normals, and a solid stays closed as stored).
GlbJson glb_primitive(const core::TriangleMesh& mesh, int material, GlbBuffers& b);

// A part's material: its colour as the base colour of a dielectric (glTF's default metallic
// factor is 1).
GlbJson glb_material(const core::Part& part);

// What a glb holds besides the buffers: the parts' nodes (node i + 1 is part i), meshes and
// materials, and any further members of the glTF object ("animations").
struct GlbScene {
  GlbJson nodes = GlbJson::array(), meshes = GlbJson::array(), materials = GlbJson::array();
  GlbJson extra = GlbJson::object();
};

// The glTF object of every glb screwmesh writes: the asset, one scene of one root node named
// `root` that turns the model's +Z up to glTF's +Y up (−90° about +X: (x, y, z) → (x, z, −y)),
// moved by `translation` (metres, glTF's axes) when given, whose children are the parts' nodes;
// then the scene's nodes, meshes, materials and extra members, then b's buffers.
GlbJson glb_document(const std::string& root, const float* translation, const GlbScene& scene, const GlbBuffers& b);

// Writes the glb container — header, JSON chunk (padded with spaces), BIN chunk — to `file`.
// Throws core::OutputError on a file over 4 GiB or an I/O failure (messages name `shown`).
void write_glb_container(std::string json, const std::string& bin, const std::filesystem::path& file,
                         const std::filesystem::path& shown);

}  // namespace screwmesh::export_

// Hostile mesh files (issue 19): truncated, lying counts, indices out of range or negative,
// non-finite coordinates, wrong magic, lying glb chunk lengths, zip bombs, looping node and
// component trees. Each is refused by import_parts with an InputError naming the file and what
// is wrong, and never crashes, aborts or allocates what the file merely claims; `check` turns
// the refusal into exit 2 and one line.
#include <functional>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "hostile_files.h"
#include "scratch_dir.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/core/error.h"

namespace screwmesh::test {
namespace {

using nlohmann::json;
using Bytes = std::function<std::string(const std::filesystem::path& dir)>;

struct Hostile {
  const char* name;
  const char* extension;
  Bytes bytes;
  const char* reason;  // a part of the InputError's reason
};

Bytes text(std::string s) { return [s](const std::filesystem::path&) { return s; }; }

Bytes glb_with(std::function<void(json&)> edit, std::string bin = triangle_bin()) {
  return [edit, bin](const std::filesystem::path&) {
    json j = triangle_gltf();
    edit(j);
    return glb(j, bin);
  };
}

Bytes three_mf(std::string model) {
  return [model](const std::filesystem::path& dir) { return zip_bytes(dir / "made.zip", {{"3D/3dmodel.model", model}}); };
}

std::string tri_ply(const std::string& faces_body) {
  return ply("ascii", kTriangleHeader, "0 0 0\n1 0 0\n0 1 0\n" + faces_body);
}

// Components nested `depth` deep, each object holding the next one `fan` times.
std::string nested_components(int depth, int fan) {
  std::string resources = kTriangleObject;
  for (int d = 2; d <= depth + 1; ++d) {
    resources += "<object id=\"" + std::to_string(d) + "\" type=\"model\"><components>";
    for (int k = 0; k < fan; ++k) resources += "<component objectid=\"" + std::to_string(d - 1) + "\"/>";
    resources += "</components></object>";
  }
  return model_xml(resources, "<item objectid=\"" + std::to_string(depth + 1) + "\"/>");
}

const Hostile kCases[] = {
    // STL
    {"empty_stl", ".stl", text(""), "not an STL file"},
    {"stl_shorter_than_header", ".stl", text(std::string(83, 'x')), "not an STL file"},
    {"stl_count_larger_than_data", ".stl", text(binary_stl(1000, kTetraFacets)), "do not fit"},
    {"stl_count_2_to_32", ".stl", text(binary_stl(0xFFFFFFFFu, kTetraFacets)), "do not fit"},
    {"stl_nan_coordinate", ".stl", text(binary_stl(1, {{0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0}})), "not finite"},
    {"stl_inf_coordinate", ".stl", text(binary_stl(1, {{0, 0, 0, 1, 0, 0, 0, INFINITY, 0}})), "not finite"},
    {"ascii_stl_truncated", ".stl", text("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"), "expected 'vertex'"},
    {"ascii_stl_nan", ".stl", text("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n"), "not a finite number"},
    {"ascii_stl_float_overflow", ".stl", text("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1e39\n"), "not a finite number"},
    {"ascii_stl_no_facet", ".stl", text("solid t\nendsolid t\n"), "holds no triangle"},
    {"ascii_stl_garbage", ".stl", text("solid t\nhello world\n"), "expected 'facet'"},
    // PLY
    {"ply_wrong_magic", ".ply", text("plx\nformat ascii 1.0\nend_header\n"), "not a PLY file"},
    {"ply_no_end_header", ".ply", text("ply\nformat ascii 1.0\nelement vertex 3\n"), "without end_header"},
    {"ply_unknown_format", ".ply", text("ply\nformat binary_middle_endian 1.0\nend_header\n"), "unknown format"},
    {"ply_unknown_type", ".ply", text(ply("ascii", "element vertex 1\nproperty float128 x\n", "")), "unknown type"},
    {"ply_index_minus_5", ".ply", text(tri_ply("3 0 1 -5\n")), "face 0: vertex index -5 out of range [0, 3)"},
    {"ply_index_2_to_31", ".ply", text(tri_ply("3 0 1 2147483647\n")), "vertex index 2147483647 out of range"},
    {"ply_index_not_integer", ".ply", text(ply("ascii", "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar float vertex_indices\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n")), "out of range"},
    {"ply_index_1e30", ".ply", text(ply("ascii", "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar double vertex_indices\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 1e30\n")), "vertex index 1e+30 out of range [0, 3)"},
    {"ply_face_list_longer_than_data", ".ply",
     text(ply("binary_little_endian", kTriangleHeader, std::string(36, '\0') + "\xff" + le32(0) + le32(1))), "longer than the data left"},
    {"ply_uint_list_count_2_to_32", ".ply",
     text(ply("binary_little_endian", "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\n",
              std::string(36, '\0') + le32(0xFFFFFFFFu) + le32(0))), "longer than the data left"},
    {"ply_vertices_shorter_than_header", ".ply",
     text(ply("binary_little_endian", "element vertex 1000\nproperty float x\nproperty float y\nproperty float z\n", std::string(36, '\0'))), "do not fit"},
    {"ply_vertex_count_2_to_62", ".ply",
     text(ply("binary_little_endian", "element vertex 4611686018427387904\nproperty float x\nproperty float y\nproperty float z\n", "")), "reading limit"},
    {"ply_face_count_huge", ".ply",
     text(ply("binary_little_endian", "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 100000000\nproperty list uchar int vertex_indices\n", std::string(36, '\0'))), "do not fit"},
    {"ply_ascii_nan", ".ply", text(ply("ascii", kTriangleHeader, "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")), "is not a number"},
    {"ply_binary_inf", ".ply",
     text(ply("binary_little_endian", kTriangleHeader, f32(INFINITY) + std::string(32, '\0') + "\x03" + le32(0) + le32(1) + le32(2))), "not finite"},
    {"ply_list_counted_by_float", ".ply", text(ply("ascii", "element face 1\nproperty list float int vertex_indices\n", "")), "float type"},
    {"ply_property_before_element", ".ply", text(ply("ascii", "property float x\n", "")), "before any element"},
    {"ply_vertex_without_z", ".ply", text(ply("ascii", "element vertex 1\nproperty float x\nproperty float y\n", "0 0\n")), "without x, y and z"},
    {"ply_negative_count", ".ply", text(ply("ascii", "element vertex -3\nproperty float x\n", "")), "count >= 0"},
    {"ply_empty_element_2_to_60", ".ply", text(ply("ascii", "element nothing 1152921504606846976\n", "")), "holds no triangle"},
    // OBJ
    {"obj_index_zero", ".obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "line 4: vertex index '0' out of range"},
    {"obj_index_beyond", ".obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "vertex index '4' out of range (3 positions"},
    {"obj_negative_beyond", ".obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), "vertex index '-4' out of range"},
    {"obj_index_2_to_63", ".obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9223372036854775807\n"), "out of range"},
    {"obj_index_garbage", ".obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x/1\n"), "vertex index 'x/1'"},
    {"obj_missing_coordinate", ".obj", text("v 1 2\n"), "line 1: a coordinate is not a finite number"},
    {"obj_nan_coordinate", ".obj", text("v 1 2 nan\n"), "not a finite number"},
    // A lone sign at the very end of the file: the fuzzer read the byte after it (fixed).
    {"obj_lone_minus_at_end", ".obj", text("v 1 2 -"), "line 1: a coordinate is not a finite number"},
    {"obj_no_face", ".obj", text("v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "holds no triangle"},
    // glb
    {"glb_wrong_magic", ".glb", text("glTX" + std::string(40, '\0')), "not a glb file"},
    {"glb_version_1", ".glb", [](const auto&) { std::string s = glb(triangle_gltf(), triangle_bin()); s[4] = 1; return s; }, "version 1"},
    {"glb_header_length_beyond_file", ".glb", text(glb(triangle_gltf(), triangle_bin(), -1, 1 << 30)), "header length"},
    {"glb_json_length_0xFFFFFFF0", ".glb", text(glb(triangle_gltf(), triangle_bin(), 0xFFFFFFF0)), "JSON chunk length 4294967280 beyond"},
    {"glb_bin_length_lies", ".glb", text(glb(triangle_gltf(), triangle_bin(), -1, -1, 1 << 20)), "BIN chunk length"},
    {"glb_json_not_json", ".glb", text(glb(json("x"), triangle_bin())), "not a JSON object"},
    {"glb_accessor_count_huge", ".glb", glb_with([](json& j) { j["accessors"][0]["count"] = 1u << 30; }), "do not fit in bufferView 0"},
    {"glb_accessor_offset_huge", ".glb", glb_with([](json& j) { j["accessors"][0]["byteOffset"] = 0xFFFFFFFFFFFFull; }), "do not fit"},
    {"glb_view_beyond_bin", ".glb", glb_with([](json& j) { j["bufferViews"][0]["byteLength"] = 4096; }), "beyond the BIN chunk"},
    {"glb_stride_too_small", ".glb", glb_with([](json& j) { j["bufferViews"][0]["byteStride"] = 4; }), "byteStride"},
    {"glb_index_out_of_range", ".glb", glb_with([](json&) {}, triangle_bin(7)), "index 7 out of range [0, 3)"},
    {"glb_negative_accessor", ".glb", glb_with([](json& j) { j["meshes"][0]["primitives"][0]["indices"] = -1; }), "not a natural number"},
    {"glb_missing_accessor", ".glb", glb_with([](json& j) { j["meshes"][0]["primitives"][0]["indices"] = 99; }), "accessors[99] does not exist"},
    {"glb_float_indices", ".glb", glb_with([](json& j) { j["accessors"][1]["componentType"] = 5126; }), "unsigned integers"},
    {"glb_sparse", ".glb", glb_with([](json& j) { j["accessors"][0]["sparse"] = json::object(); }), "sparse"},
    {"glb_uri_buffer", ".glb", glb_with([](json& j) { j["buffers"][0]["uri"] = "/etc/passwd"; }), "no uri"},
    {"glb_node_loop", ".glb", glb_with([](json& j) { j["nodes"][0]["children"] = {0}; }), "reached twice"},
    {"glb_two_parents", ".glb", glb_with([](json& j) {
       j["nodes"] = json::parse(R"([{"children":[2]},{"children":[2]},{"mesh":0}])");
       j["scenes"][0]["nodes"] = {0, 1};
     }), "node 2 is reached twice"},
    {"glb_missing_node", ".glb", glb_with([](json& j) { j["scenes"][0]["nodes"] = {5}; }), "node 5 does not exist"},
    {"glb_matrix_wrong_size", ".glb", glb_with([](json& j) { j["nodes"][0]["matrix"] = {1, 0, 0}; }), "not 16 numbers"},
    {"glb_transform_overflows", ".glb", glb_with([](json& j) { j["nodes"][0]["scale"] = {1e300, 1e300, 1e300}; }), "beyond float range"},
    {"glb_zero_rotation", ".glb", glb_with([](json& j) { j["nodes"][0]["rotation"] = {0, 0, 0, 0}; }), "not a rotation"},
    {"glb_name_not_string", ".glb", glb_with([](json& j) { j["nodes"][0]["name"] = 5; }), "glTF JSON"},
    // 3MF
    {"threemf_not_a_zip", ".3mf", text("PK\x03\x04 not really a zip"), "not a readable 3MF"},
    {"threemf_no_model", ".3mf", [](const auto& dir) { return zip_bytes(dir / "z.zip", {{"other.txt", "x"}}); }, "no model part"},
    {"threemf_index_out_of_range", ".3mf",
     three_mf(model_xml(R"(<object id="1"><mesh><vertices><vertex x="0" y="0" z="0"/></vertices><triangles><triangle v1="0" v2="0" v3="3"/></triangles></mesh></object>)", R"(<item objectid="1"/>)")),
     "triangle 0: vertex index 3 out of range [0, 1)"},
    {"threemf_index_negative", ".3mf",
     three_mf(model_xml(R"(<object id="1"><mesh><vertices><vertex x="0" y="0" z="0"/></vertices><triangles><triangle v1="-5" v2="0" v3="0"/></triangles></mesh></object>)", R"(<item objectid="1"/>)")),
     "vertex index -5 out of range"},
    {"threemf_nan_vertex", ".3mf",
     three_mf(model_xml(R"(<object id="1"><mesh><vertices><vertex x="nan" y="0" z="0"/></vertices></mesh></object>)", "")), "not a finite number"},
    {"threemf_truncated_model", ".3mf", three_mf(model_xml(kTriangleObject, R"(<item objectid="1"/>)").substr(0, 200)), "cut off"},
    {"threemf_item_without_object", ".3mf", three_mf(model_xml(kTriangleObject, R"(<item objectid="9"/>)")), "no object with id 9"},
    {"threemf_component_loop", ".3mf",
     three_mf(model_xml(R"(<object id="1"><components><component objectid="2"/></components></object><object id="2"><components><component objectid="1"/></components></object>)", R"(<item objectid="1"/>)")),
     "nested deeper than 32"},
    {"threemf_instancing_bomb", ".3mf", three_mf(nested_components(30, 4)), "reading limit"},
    {"threemf_bad_transform", ".3mf", three_mf(model_xml(kTriangleObject, R"(<item objectid="1" transform="1 0 0"/>)")), "transform"},
    {"threemf_duplicate_object", ".3mf", three_mf(model_xml(kTriangleObject + kTriangleObject, "")), "two objects with id 1"},
    // Every reader: an extension nothing reads
    {"unknown_extension", ".dae", text("<COLLADA/>"), "unknown mesh file extension '.dae'"},
};

class HostileFile : public ScratchDir, public ::testing::WithParamInterface<Hostile> {};

TEST_P(HostileFile, IsRefusedWithAnInputErrorNamingTheFileAndTheFault) {
  const Hostile& c = GetParam();
  const auto path = dir / (std::string("hostile") + c.extension);
  const std::string bytes = c.bytes(dir);
  { std::ofstream(path, std::ios::binary) << bytes; }
  try {
    const auto parts = export_::import_parts(path);
    ADD_FAILURE() << "read " << parts.size() << " parts";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field_path, path.string());
    EXPECT_NE(e.reason.find(c.reason), std::string::npos) << e.reason;
    EXPECT_EQ(e.reason.find('\n'), std::string::npos) << e.reason;  // one line on stderr
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, HostileFile, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace screwmesh::test

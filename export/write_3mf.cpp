#include "write_3mf.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Model/COM/NMR_DLLInterfaces.h>
#include <zip.h>

#include "colour_channel.h"
#include "content_uuid.h"
#include "screwmesh/core/error.h"
#include "screwmesh/core/part.h"

namespace screwmesh::export_ {
namespace {

using namespace NMR;

// Owns one lib3mf handle.
struct Handle {
  PLib3MFBase* p = nullptr;
  Handle() = default;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (p) lib3mf_release(p);
  }
};

void check(LIB3MFRESULT r, PLib3MFBase* owner, const char* what) {
  if (r == LIB3MF_OK) return;
  std::string message = std::string("3MF: ") + what + " failed";
  DWORD code = 0;
  LPCSTR text = nullptr;
  if (owner && lib3mf_getlasterror(owner, &code, &text) == LIB3MF_OK && text) message += std::string(": ") + text;
  throw core::OutputError(message);
}

// The bytes a part's object is made of (name, colour, float positions, indices): its UUID's content.
std::string object_content(const core::Part& part, const std::vector<MODELMESHVERTEX>& vertices,
                           const std::vector<MODELMESHTRIANGLE>& triangles) {
  std::string bytes = part.name;
  bytes += '\0';
  for (const std::uint8_t c : colour_channels(part.color)) bytes += char(c);
  bytes.append(reinterpret_cast<const char*>(vertices.data()), vertices.size() * sizeof(MODELMESHVERTEX));
  bytes.append(reinterpret_cast<const char*>(triangles.data()), triangles.size() * sizeof(MODELMESHTRIANGLE));
  return bytes;
}

// Writes the package `zipped` (as lib3mf made it) to path with libzip, entry by entry; errors
// name `shown`. lib3mf 1.8 gives every entry a ZIP64 extra field, which the unzip inside assimp
// 5.2 cannot open ("Filestream is nullptr": the file would not re-import); libzip writes ZIP64
// only for entries that need it.
void rezip(const std::vector<BYTE>& zipped, const std::filesystem::path& path, const std::filesystem::path& shown) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(zipped.data(), zipped.size(), 0, &error);
  zip_t* in = source ? zip_open_from_source(source, ZIP_RDONLY, &error) : nullptr;
  if (!in) {
    if (source) zip_source_free(source);
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw core::OutputError("3MF: reading lib3mf's package: " + why);
  }
  int code = 0;
  zip_t* out = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (!out) {
    zip_close(in);
    zip_error_init_with_code(&error, code);
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw core::OutputError(shown.string() + ": " + why);
  }
  auto fail = [&](const std::string& why) {
    zip_discard(out);
    zip_close(in);
    throw core::OutputError(shown.string() + ": " + why);
  };
  std::vector<std::string> contents;  // libzip reads the buffers at zip_close
  const zip_int64_t n = zip_get_num_entries(in, 0);
  contents.reserve(std::size_t(n));
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    if (zip_stat_index(in, zip_uint64_t(i), 0, &st) != 0) fail(zip_strerror(in));
    zip_file_t* entry = zip_fopen_index(in, zip_uint64_t(i), 0);
    if (!entry) fail(zip_strerror(in));
    std::string& data = contents.emplace_back(std::size_t(st.size), '\0');
    const zip_int64_t got = zip_fread(entry, data.data(), data.size());
    zip_fclose(entry);
    if (got != zip_int64_t(data.size())) fail("3MF: short read of " + std::string(st.name));
    zip_source_t* s = zip_source_buffer(out, data.data(), data.size(), 0);
    const zip_int64_t index = s ? zip_file_add(out, st.name, s, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0) {
      if (s) zip_source_free(s);
      fail(zip_strerror(out));
    }
    // A fixed date (1980-01-01 00:00, the first DOS date), not the time of writing: one spec, one file.
    if (zip_file_set_dostime(out, zip_uint64_t(index), 0, (1 << 5) | 1, 0) != 0) fail(zip_strerror(out));
  }
  if (zip_close(out) != 0) {
    const std::string why = zip_strerror(out);
    zip_discard(out);
    zip_close(in);
    throw core::OutputError(shown.string() + ": " + why);
  }
  zip_close(in);
}

}  // namespace

void write_3mf(std::span<const core::Part> parts, const std::filesystem::path& path,
               const std::filesystem::path& shown) {
  Handle model;
  check(lib3mf_createmodel(&model.p), nullptr, "creating the model");
  check(lib3mf_model_setunit(model.p, MODELUNIT_MILLIMETER), model.p, "setting the unit");

  Handle materials;
  check(lib3mf_model_addbasematerialgroup(model.p, &materials.p), model.p, "adding base materials");
  DWORD group_id = 0;
  check(lib3mf_basematerial_getresourceid(materials.p, &group_id), materials.p, "reading the material id");

  std::string build_content;  // the objects' UUIDs, in order
  for (const core::Part& part : parts) {
    DWORD material = 0;
    const auto [r, g, b] = colour_channels(part.color);
    check(lib3mf_basematerial_addmaterialutf8(materials.p, part.name.c_str(), r, g, b, &material), materials.p,
          "adding a material");
    // addmaterial leaves alpha 0 (transparent); a printed part is opaque.
    check(lib3mf_basematerial_setdisplaycolorrgba(materials.p, material, r, g, b, 255), materials.p,
          "colouring a material");

    std::vector<MODELMESHVERTEX> vertices(part.mesh.vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v)
      for (int k = 0; k < 3; ++k) vertices[v].m_fPosition[k] = float(part.mesh.vertices[v][k]);
    std::vector<MODELMESHTRIANGLE> triangles(part.mesh.triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) triangles[t].m_nIndices[k] = part.mesh.triangles[t][k];

    Handle object;
    check(lib3mf_model_addmeshobject(model.p, &object.p), model.p, "adding a mesh object");
    check(lib3mf_object_setnameutf8(object.p, part.name.c_str()), object.p, "naming an object");
    const std::string uuid = content_uuid(object_content(part, vertices, triangles));
    check(lib3mf_object_setuuidutf8(object.p, uuid.c_str()), object.p, "setting an object's UUID");
    build_content += uuid;
    check(lib3mf_meshobject_setgeometry(object.p, vertices.data(), DWORD(vertices.size()), triangles.data(),
                                        DWORD(triangles.size())),
          object.p, "setting the geometry");
    Handle property;
    check(lib3mf_object_createdefaultpropertyhandler(object.p, &property.p), object.p, "colouring an object");
    check(lib3mf_defaultpropertyhandler_setbasematerial(property.p, group_id, material), property.p,
          "colouring an object");
    Handle item;
    check(lib3mf_model_addbuilditem(model.p, object.p, nullptr, &item.p), model.p, "adding a build item");
    check(lib3mf_builditem_setuuidutf8(item.p, content_uuid("build item of " + uuid).c_str()), item.p,
          "setting a build item's UUID");
  }
  check(lib3mf_model_setbuilduuidutf8(model.p, content_uuid("build of " + build_content).c_str()), model.p,
        "setting the build's UUID");

  Handle writer;
  check(lib3mf_model_querywriter(model.p, "3mf", &writer.p), model.p, "creating the writer");
  ULONG64 size = 0;
  check(lib3mf_writer_getstreamsize(writer.p, &size), writer.p, "sizing the package");
  std::vector<BYTE> zipped(size);
  check(lib3mf_writer_writetobuffer(writer.p, zipped.data(), size), writer.p, "writing the package");
  rezip(zipped, path, shown);
}

}  // namespace screwmesh::export_

// The 3MF file as the 3MF consortium's own reader (lib3mf) sees it, independently of the assimp
// path the round-trip tests take: unit millimetre, one build item per part (assimp 5.2's own
// writer leaves <build/> empty when the mesh hangs on the root node), the part's name on its
// object, an opaque display colour, and coordinates to the float.
#include <cmath>

#include <gtest/gtest.h>
#include <Model/COM/NMR_DLLInterfaces.h>

#include "export_fixture.h"
#include "screwmesh/export/write_mesh.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::test {
namespace {

using namespace NMR;

struct Handle {
  PLib3MFBase* p = nullptr;
  ~Handle() {
    if (p) lib3mf_release(p);
  }
};

struct ReadObject {
  std::string name;
  std::size_t triangles = 0;
  Box box;
  BYTE rgba[4] = {0, 0, 0, 0};
};

std::vector<ReadObject> read_with_lib3mf(const std::filesystem::path& path, DWORD& unit) {
  Handle model, reader, items;
  EXPECT_EQ(lib3mf_createmodel(&model.p), LIB3MF_OK);
  EXPECT_EQ(lib3mf_model_queryreader(model.p, "3mf", &reader.p), LIB3MF_OK);
  EXPECT_EQ(lib3mf_reader_readfromfileutf8(reader.p, path.c_str()), LIB3MF_OK);
  EXPECT_EQ(lib3mf_model_getunit(model.p, &unit), LIB3MF_OK);
  EXPECT_EQ(lib3mf_model_getbuilditems(model.p, &items.p), LIB3MF_OK);
  std::vector<ReadObject> objects;
  BOOL more = false;
  while (lib3mf_builditemiterator_movenext(items.p, &more) == LIB3MF_OK && more) {
    Handle item, property, materials, object_handle;
    PLib3MFModelObjectResource* object = nullptr;  // a new reference: released with the handle
    EXPECT_EQ(lib3mf_builditemiterator_getcurrent(items.p, &item.p), LIB3MF_OK);
    EXPECT_EQ(lib3mf_builditem_getobjectresource(item.p, &object), LIB3MF_OK);
    object_handle.p = object;
    ReadObject r;
    char name[256] = {};
    ULONG needed = 0;
    EXPECT_EQ(lib3mf_object_getnameutf8(object, name, sizeof name, &needed), LIB3MF_OK);
    r.name = name;
    DWORD count = 0, vertex_count = 0;
    EXPECT_EQ(lib3mf_meshobject_gettrianglecount(object, &count), LIB3MF_OK);
    r.triangles = count;
    EXPECT_EQ(lib3mf_meshobject_getvertexcount(object, &vertex_count), LIB3MF_OK);
    std::vector<MODELMESHVERTEX> vertices(vertex_count);
    EXPECT_EQ(lib3mf_meshobject_getvertices(object, vertices.data(), vertex_count, nullptr), LIB3MF_OK);
    for (const auto& v : vertices) {
      const Vec3 p(v.m_fPosition[0], v.m_fPosition[1], v.m_fPosition[2]);
      r.box.lo = r.box.lo.cwiseMin(p);
      r.box.hi = r.box.hi.cwiseMax(p);
    }
    DWORD group = 0, index = 0;
    EXPECT_EQ(lib3mf_object_createdefaultpropertyhandler(object, &property.p), LIB3MF_OK);
    EXPECT_EQ(lib3mf_defaultpropertyhandler_getbasematerial(property.p, &group, &index), LIB3MF_OK);
    EXPECT_EQ(lib3mf_model_getbasematerialbyid(model.p, group, &materials.p), LIB3MF_OK);
    EXPECT_EQ(lib3mf_basematerial_getdisplaycolor(materials.p, index, &r.rgba[0], &r.rgba[1], &r.rgba[2], &r.rgba[3]),
              LIB3MF_OK);
    objects.push_back(r);
  }
  return objects;
}

class ThreeMf : public ScratchDir {};

TEST_F(ThreeMf, Lib3mfReadsUnitsBuildItemsNamesColoursAndCoordinates) {
  const auto parts = three_parts();
  const auto path = dir / "assembly.3mf";
  export_::write_mesh(parts, path, export_::MeshFormat::threemf);
  DWORD unit = 99;
  const auto objects = read_with_lib3mf(path, unit);
  EXPECT_EQ(unit, DWORD(MODELUNIT_MILLIMETER));
  ASSERT_EQ(objects.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    SCOPED_TRACE(parts[i].name);
    EXPECT_EQ(objects[i].name, parts[i].name);
    EXPECT_EQ(objects[i].triangles, parts[i].mesh.triangle_count());
    EXPECT_LT(box_distance(objects[i].box, bounding_box(parts[i].mesh)), 1e-6);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(objects[i].rgba[k], BYTE(std::lround(255 * parts[i].color[k])));
    EXPECT_EQ(objects[i].rgba[3], 255);
  }
}

}  // namespace
}  // namespace screwmesh::test

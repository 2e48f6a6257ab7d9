// The per-part files of a scene: every file named after its part, all staged until one commit,
// each re-importing with its part's triangle count.
#include <gtest/gtest.h>

#include "export_fixture.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/import_mesh.h"
#include "screwmesh/export/write_part_files.h"

namespace screwmesh::test {
namespace {

class PartFiles : public ScratchDir {};

TEST_F(PartFiles, FileNamesAreSafeAndAsciiStlIsSetApart) {
  EXPECT_EQ(export_::file_name("link-1", export_::MeshFormat::stl_binary), "link-1.stl");
  EXPECT_EQ(export_::file_name("link-1", export_::MeshFormat::stl_ascii), "link-1-ascii.stl");
  EXPECT_EQ(export_::file_name("a/b c", export_::MeshFormat::threemf), "a_b_c.3mf");
  EXPECT_EQ(export_::file_name("../x", export_::MeshFormat::obj), ".._x.obj");
}

TEST_F(PartFiles, EveryPartInEveryFormatAfterOneCommit) {
  const auto parts = three_parts();
  core::AtomicOutput out;
  const auto written = export_::write_part_files(parts, dir, export_::all_formats(), out);
  // Only temporaries so far (".NAME.tmp-PID-N", AtomicOutput), one a file: 3 × 6 formats and each OBJ's .mtl.
  const auto staged = listing();
  EXPECT_EQ(staged.size(), written.size() + parts.size());
  for (const auto& name : staged) EXPECT_TRUE(name.starts_with(".") && name.find(".tmp-") != std::string::npos) << name;
  out.commit();
  ASSERT_EQ(written.size(), export_::all_formats().size() * parts.size());
  for (const auto& w : written) {
    SCOPED_TRACE(w.path.string());
    const std::size_t expected =
        std::find_if(parts.begin(), parts.end(), [&](auto& p) { return p.name == w.part; })->mesh.triangle_count();
    EXPECT_EQ(w.triangles, expected);
    EXPECT_EQ(export_::import_mesh(w.path).triangle_count(), expected);
  }
  // 3 files × 6 formats, plus the .mtl of each OBJ; no temporary left.
  EXPECT_EQ(listing().size(), written.size() + parts.size());
  for (const auto& name : listing()) EXPECT_NE(name.front(), '.') << name;
}

TEST_F(PartFiles, ClashingFileNamesAreRefusedAndNothingIsWritten) {
  auto parts = three_parts();
  parts[1].name = "cube 1";  // file name cube_1.stl …
  parts[0].name = "cube_1";  // … clashes with this one
  {
    core::AtomicOutput out;
    EXPECT_THROW(export_::write_part_files(parts, dir, export_::all_formats(), out), core::OutputError);
  }
  EXPECT_TRUE(listing().empty());
}

}  // namespace
}  // namespace screwmesh::test

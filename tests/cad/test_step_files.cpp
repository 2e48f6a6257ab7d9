// Every STEP file the default sample writes, read back by OCCT: valid, closed, exact surfaces
// (planes, cylinders, cones) only, the volume and size of the same part's mesh, named solids,
// the same bytes from the same spec; and a solid without an exact B-rep refused.
#include <algorithm>

#include <BRepBndLib.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepCheck_Shell.hxx>
#include <BRepGProp.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include "screwmesh/export/import_mesh.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/mesh/mesh_validity.h"
#include "step_run.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

class StepFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path tmp = fs::temp_directory_path() / ("screwmesh-step-" + std::to_string(::getpid()));
    first = new fs::path(tmp / "first");
    second = new fs::path(tmp / "second");
    fs::create_directories(tmp);
    codes[0] = run_into(*first, step_spec());
    codes[1] = run_into(*second, step_spec());
  }
  static void TearDownTestSuite() {
    fs::remove_all(first->parent_path());
    delete first;
    delete second;
  }
  // The parts with a STEP file: the print's only when it is written (its printability analysis
  // refuses it on every sample today; issue 25).
  static std::vector<std::string> step_parts() {
    std::vector<std::string> parts{"link-1",      "link-2",           "link-3",     "link-4",     "assembly",
                                   "tetrahedron", "clearance-coupon", "kit-link-1", "kit-link-2", "kit-link-3",
                                   "kit-link-4"};
    if (fs::exists(*first / "print.stl")) parts.push_back("print");
    return parts;
  }
  // How many solids a part's file holds: the assembly's and the print's four links, the coupon's
  // pin and ring of each of its five joints.
  static int solids_of(const std::string& part) {
    return part == "assembly" || part == "print" ? 4 : part == "clearance-coupon" ? 10 : 1;
  }
  static fs::path* first;
  static fs::path* second;
  static int codes[2];
  // The checks, each over every file of the two runs (one test: each test of a suite is a
  // process of its own under ctest, and each process would run the sample twice again).
  static void TheRunWritesOneStepFilePerPart();
  static void EverySolidIsValidClosedAndMadeOfPlanesCylindersAndCones();
  static void EachSolidHasTheVolumeAndSizeOfItsMesh();
  static void MultiPartFilesHoldOneNamedSolidPerPart();
  static void TheSameSpecWritesTheSameBytes();
  static void ThePrintHasAStepFileExactlyWhenItIsWritten();
};
fs::path* StepFiles::first = nullptr;
fs::path* StepFiles::second = nullptr;
int StepFiles::codes[2] = {-1, -1};

struct FaceKinds {
  int plane = 0, cylinder = 0, cone = 0, sphere = 0, ruled = 0, other = 0;
};

// A B-spline surface of degree 1 across: ruled, as the oblique cones from a keel's point to an
// arc of a rod's end (exact: a rational arc joined to a point by lines).
bool ruled(const BRepAdaptor_Surface& s) {
  return s.GetType() == GeomAbs_BSplineSurface && (s.UDegree() == 1 || s.VDegree() == 1);
}

FaceKinds face_kinds(const TopoDS_Shape& s) {
  FaceKinds k;
  for (TopExp_Explorer x(s, TopAbs_FACE); x.More(); x.Next()) {
    switch (BRepAdaptor_Surface(TopoDS::Face(x.Current())).GetType()) {
      case GeomAbs_Plane: ++k.plane; break;
      case GeomAbs_Cylinder: ++k.cylinder; break;
      case GeomAbs_Cone: ++k.cone; break;
      case GeomAbs_Sphere: ++k.sphere; break;
      default: ruled(BRepAdaptor_Surface(TopoDS::Face(x.Current()))) ? ++k.ruled : ++k.other; break;
    }
  }
  return k;
}

double volume(const TopoDS_Shape& s) {
  GProp_GProps p;
  BRepGProp::VolumeProperties(s, p);
  return p.Mass();
}

void StepFiles::TheRunWritesOneStepFilePerPart() {
  ASSERT_EQ(codes[0], 0);
  for (const std::string& part : step_parts()) EXPECT_TRUE(fs::is_regular_file(*first / (part + ".step"))) << part;
}

void StepFiles::EverySolidIsValidClosedAndMadeOfPlanesCylindersAndCones() {
  ASSERT_EQ(codes[0], 0);
  for (const std::string& part : step_parts()) {
    const TopoDS_Shape s = read_step(*first / (part + ".step"));
    ASSERT_FALSE(s.IsNull()) << part;
    EXPECT_TRUE(BRepCheck_Analyzer(s).IsValid()) << part;
    int solids = 0;
    for (TopExp_Explorer x(s, TopAbs_SOLID); x.More(); x.Next()) ++solids;
    EXPECT_EQ(solids, solids_of(part)) << part;
    for (TopExp_Explorer x(s, TopAbs_SHELL); x.More(); x.Next())
      EXPECT_EQ(BRepCheck_Shell(TopoDS::Shell(x.Current())).Closed(), BRepCheck_NoError) << part;
    const FaceKinds k = face_kinds(s);
    EXPECT_EQ(k.other, 0) << part << ": a face neither plane, cylinder, cone, sphere nor ruled (a triangulation or a spline)";
    const bool kit = part.rfind("kit-", 0) == 0;
    if (!kit) {
      EXPECT_EQ(k.ruled + k.sphere, 0) << part << ": only the kit's keels make oblique cones and balls";
    }
    if (kit) {
      // The boss and the ring outside and in their holes, and the bar's rods are cylinders (the
      // mesh has polygons there); the planes are the keels' flanks and flat, the ends and the
      // holes' crowns, where the mesh has planes too; the keels' oblique cones ruled.
      EXPECT_GE(k.cylinder, 6) << part;
      EXPECT_LE(k.plane, 40) << part;
      EXPECT_GT(k.ruled, 0) << part;
    } else if (part == "tetrahedron") {  // four planes, as its mesh
      EXPECT_EQ(k.plane, 4);
      EXPECT_EQ(k.cylinder + k.cone, 0);
    } else if (part == "clearance-coupon") {
      // Per joint: the pin's collar, shaft and head rim and the ring's outside, bore and foot are
      // cylinders, the 47° collar, head and two countersinks cones; each of the 15 dots a
      // cylinder. Planes only the bed's faces, the tops and the dots' tops (2 + 2 a joint, one a
      // dot), where the mesh has a facet a chord.
      EXPECT_EQ(k.cone, 4 * 5);
      EXPECT_GE(k.cylinder, 6 * 5 + 15);
      EXPECT_LE(k.plane, 4 * 5 + 15);
    } else {
      // Each link's cylinders: at least one rod, the boss, the pin, the head and the ring inside
      // and out; its planes only the flat ends and shoulders (18 for a cranked link), where its
      // mesh has a plane a facet (over 1000).
      const int links = solids_of(part);
      EXPECT_GE(k.cylinder, 6 * links) << part;
      EXPECT_LE(k.plane, 24 * links) << part;
    }
  }
}

void StepFiles::EachSolidHasTheVolumeAndSizeOfItsMesh() {
  ASSERT_EQ(codes[0], 0);
  for (const std::string& part : step_parts()) {
    const TopoDS_Shape s = read_step(*first / (part + ".step"));
    const core::TriangleMesh m = export_::import_mesh(*first / (part + ".stl"));
    const double mesh_volume = mesh::check_mesh(m).volume, exact = volume(s);
    // The mesh's pins and bosses are inscribed polygons, its holes circumscribed: a little under
    // (the tetrahedron's mesh is its exact solid, but for the STL's single-precision floats).
    EXPECT_NEAR(exact, mesh_volume, 0.005 * exact) << part;
    EXPECT_GT(exact, mesh_volume - 1e-6 * exact) << part;
    Bnd_Box box;
    BRepBndLib::AddOptimal(s, box, false, false);
    double lo[3], hi[3];
    box.Get(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    geom::Vec3 mlo = m.vertices.front(), mhi = mlo;
    for (const geom::Vec3& v : m.vertices) mlo = mlo.cwiseMin(v), mhi = mhi.cwiseMax(v);
    for (int a = 0; a < 3; ++a) {  // the same place, within the chordal error (0.05 mm) and a margin
      EXPECT_NEAR(lo[a], mlo[a], 0.1) << part << " axis " << a;
      EXPECT_NEAR(hi[a], mhi[a], 0.1) << part << " axis " << a;
    }
  }
}

void StepFiles::MultiPartFilesHoldOneNamedSolidPerPart() {
  ASSERT_EQ(codes[0], 0);
  const std::string assembly = slurp_file(*first / "assembly.step");
  for (int i = 1; i <= 4; ++i)
    EXPECT_NE(assembly.find("MANIFOLD_SOLID_BREP('link-" + std::to_string(i) + "'"), std::string::npos) << i;
  EXPECT_NE(slurp_file(*first / "link-2.step").find("MANIFOLD_SOLID_BREP('link-2'"), std::string::npos);
  EXPECT_NE(assembly.find("PRODUCT('assembly'"), std::string::npos);
  EXPECT_NE(assembly.find("SI_UNIT(.MILLI.,.METRE.)"), std::string::npos);
}

void StepFiles::TheSameSpecWritesTheSameBytes() {
  ASSERT_EQ(codes[0], 0);
  ASSERT_EQ(codes[1], 0);
  for (const std::string& part : step_parts()) {
    const std::string a = slurp_file(*first / (part + ".step")), b = slurp_file(*second / (part + ".step"));
    EXPECT_FALSE(a.empty()) << part;
    EXPECT_TRUE(a == b) << part;
    EXPECT_NE(a.find("'2000-01-01T00:00:00'"), std::string::npos) << part;  // the fixed time stamp
  }
}

// The print follows its printability analysis: refused, neither print.stl nor print.step, and
// the refusal in report.json.
void StepFiles::ThePrintHasAStepFileExactlyWhenItIsWritten() {
  ASSERT_EQ(codes[0], 0);
  EXPECT_EQ(fs::exists(*first / "print.step"), fs::exists(*first / "print.stl"));
  const nlohmann::json report = nlohmann::json::parse(slurp_file(*first / "report.json"));
  ASSERT_TRUE(report.contains("print"));
  const std::string refusal = report["print"].value("refusal", "");
  EXPECT_EQ(refusal.empty(), fs::exists(*first / "print.step")) << refusal;
}

TEST_F(StepFiles, EveryFileOfTheDefaultSampleIsExactValidAndTheSame) {
  {
    SCOPED_TRACE("TheRunWritesOneStepFilePerPart");
    TheRunWritesOneStepFilePerPart();
  }
  {
    SCOPED_TRACE("EverySolidIsValidClosedAndMadeOfPlanesCylindersAndCones");
    EverySolidIsValidClosedAndMadeOfPlanesCylindersAndCones();
  }
  {
    SCOPED_TRACE("EachSolidHasTheVolumeAndSizeOfItsMesh");
    EachSolidHasTheVolumeAndSizeOfItsMesh();
  }
  {
    SCOPED_TRACE("MultiPartFilesHoldOneNamedSolidPerPart");
    MultiPartFilesHoldOneNamedSolidPerPart();
  }
  {
    SCOPED_TRACE("TheSameSpecWritesTheSameBytes");
    TheSameSpecWritesTheSameBytes();
  }
  {
    SCOPED_TRACE("ThePrintHasAStepFileExactlyWhenItIsWritten");
    ThePrintHasAStepFileExactlyWhenItIsWritten();
  }
}

TEST(StepRefusal, ASolidWithoutAnExactBRepIsRefusedNamingIt) {
  const fs::path dir = fs::temp_directory_path() / ("screwmesh-step-refused-" + std::to_string(::getpid()));
  std::string spec = step_spec();
  spec.replace(spec.find("\"links\""), 7, "\"cylindroid\",\"links\"");
  std::string err;
  EXPECT_EQ(run_into(dir, spec, &err), 2);
  EXPECT_NE(err.find("formats"), std::string::npos) << err;
  EXPECT_NE(err.find("\"cylindroid\""), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(!fs::exists(dir) || fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace screwmesh::test

// docs/cli.md, "The output folder", what DIR may hold and what a failed run leaves: empty, absent
// or an earlier output (replaced whole); anything else refused and untouched; leftovers of a
// killed run put right; a commit failing half-way undone; DIR on another file system; failed
// writes. Signals, the lock and batches: test_output_folder_runs.cpp.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "output_folder_fixture.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class OutputFolder : public OutputFolderTest {};

// The paths a manifest lists, sorted.
std::set<std::string> listed(const fs::path& out) {
  const json m = json::parse(slurp(out / "manifest.json"));
  std::set<std::string> paths;
  for (const char* list : {"outputs", "figures"})
    for (const json& row : m[list]) paths.insert(row["path"].get<std::string>());
  return paths;
}

// Every regular file under out but the manifest and reports (report.json, report.html and its
// report-assets/) and an OBJ's materials: exactly what the manifest lists.
void expect_whole_output(const fs::path& out) {
  std::set<std::string> files;
  for (const auto& [rel, what] : snapshot(out))
    if (what != "<dir>" && rel != "manifest.json" && rel != "report.json" && rel != "report.html" &&
        !rel.starts_with("report-assets/") && fs::path(rel).extension() != ".mtl")
      files.insert(rel);
  EXPECT_EQ(files, listed(out));
}

TEST_F(OutputFolder, AbsentDirIsMadeWithItsParents) {
  const auto r = run(q(write("s.json", small_spec())), dir / "a" / "b" / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_whole_output(dir / "a" / "b" / "out");
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

TEST_F(OutputFolder, EmptyDirIsFilled) {
  fs::create_directories(dir / "out");
  ASSERT_EQ(run(q(write("s.json", small_spec())), dir / "out").exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "tetrahedron.stl"));
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

TEST_F(OutputFolder, EarlierOutputIsReplacedWhole) {
  earlier_output(dir / "out", small_spec(R"("stl", "ply")", kSmallFigure));
  ASSERT_TRUE(fs::exists(dir / "out" / "figures" / "parts.png"));
  const auto r = run(q(write("s.json", small_spec(R"("obj")"))), dir / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // nothing of the earlier output stays: no STL, no PLY, no figures folder
  EXPECT_EQ(listed(dir / "out"), std::set<std::string>{"tetrahedron.obj"});
  expect_whole_output(dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out" / "tetrahedron.mtl"));
  EXPECT_FALSE(fs::exists(dir / "out" / "figures"));
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

TEST_F(OutputFolder, TrailingSlashOnDirIsTheSameDir) {
  earlier_output(dir / "out", small_spec());
  const auto r = run_cli("run " + q(write("s.json", small_spec(R"("ply")"))) + " --out " + q(dir / "out") + "/");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listed(dir / "out"), std::set<std::string>{"tetrahedron.ply"});
}

// Each case: what a user has in DIR, and what the refusal names.
struct Refusal {
  std::string name;
  std::map<std::string, std::string> files;  // path in DIR → bytes
  std::string names;
};

class RefusedDir : public OutputFolder, public ::testing::WithParamInterface<Refusal> {};

TEST_P(RefusedDir, IsLeftUntouchedWithExitTwoNamingDirAndTheEntry) {
  const fs::path out = dir / "out";
  for (const auto& [path, bytes] : GetParam().files) write("out/" + path, bytes);
  const auto before = snapshot(dir);
  const auto r = run(q(dir / "s.json"), out);  // s.json does not exist: DIR is judged first
  expect_input_error(r, "--out " + out.string() + ": " + GetParam().names);
  EXPECT_EQ(snapshot(dir), before);
}

const char* kManifest = R"({"outputs": [{"path": "a.stl", "part": "tetrahedron", "format": "stl", "triangles": 4,
  "valid": true}], "figures": []})";

INSTANTIATE_TEST_SUITE_P(
    Cases, RefusedDir,
    ::testing::Values(
        Refusal{"UserReport", {{"report.json", "{\"mine\": 1}"}}, "report.json: not from an earlier screwmesh run"},
        Refusal{"UnknownFile", {{"notes.txt", "x"}}, "notes.txt: not from an earlier screwmesh run"},
        Refusal{"HiddenUserFile", {{".profile", "x"}}, ".profile: not from an earlier"},
        Refusal{"LookalikeOfOurLock", {{".screwmesh-notes", "x"}}, ".screwmesh-notes: not from"},
        Refusal{"ExtraFileBesideEarlierOutput", {{"manifest.json", kManifest}, {"a.stl", "x"}, {"notes.txt", "y"}},
                "notes.txt: not part of the earlier screwmesh output"},
        Refusal{"ExtraFileInAListedFolder",
                {{"manifest.json", R"({"outputs": [], "figures": [{"path": "figures/f.png", "width": 1, "height": 1}]})"},
                 {"figures/f.png", "x"}, {"figures/mine.png", "y"}},
                "figures/mine.png: not part of the earlier"},
        Refusal{"ManifestNotJson", {{"manifest.json", "not json"}}, "manifest.json: is not a screwmesh manifest"},
        Refusal{"ManifestOfAnotherShape", {{"manifest.json", R"({"outputs": "all"})"}}, "manifest.json: is not a screwmesh manifest"},
        Refusal{"ManifestRowOfAnotherShape", {{"manifest.json", R"({"outputs": [{"path": "a.stl"}], "figures": []})"}, {"a.stl", ""}},
                "manifest.json: is not a screwmesh manifest (a row of \"outputs\""},
        Refusal{"ManifestListingAParent",
                {{"manifest.json", R"({"outputs": [], "figures": [{"path": "../victim", "width": 1, "height": 1}]})"}},
                "manifest.json: is not a screwmesh manifest"},
        Refusal{"ManifestListingAnAbsolutePath",
                {{"manifest.json", R"({"outputs": [], "figures": [{"path": "/etc/passwd", "width": 1, "height": 1}]})"}},
                "manifest.json: is not a screwmesh manifest"}),
    [](const auto& info) { return info.param.name; });

TEST_F(OutputFolder, SymlinkInsideAnEarlierOutputIsRefusedAndItsTargetKept) {
  earlier_output(dir / "out", small_spec());
  write("victim.stl", "precious");
  fs::remove(dir / "out" / "tetrahedron.stl");
  fs::create_symlink(dir / "victim.stl", dir / "out" / "tetrahedron.stl");
  const fs::path spec = write("s.json", small_spec());
  const auto before = snapshot(dir);
  expect_input_error(run(q(spec), dir / "out"), "tetrahedron.stl: not part of the earlier");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolder, DirThatIsAFileIsRefused) {
  write("out", "a file");
  expect_input_error(run(q(write("s.json", small_spec())), dir / "out"), "is not a folder");
  EXPECT_EQ(slurp(dir / "out"), "a file");
}

TEST_F(OutputFolder, DirThatIsADanglingSymlinkIsRefused) {
  fs::create_directory_symlink(dir / "nowhere", dir / "out");
  expect_input_error(run(q(write("s.json", small_spec())), dir / "out"), "is not a folder");
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
}

TEST_F(OutputFolder, DirUnderAFileIsRefusedAndNothingIsMade) {
  write("file", "a file");
  const auto before = snapshot(dir);
  expect_input_error(run(q(dir / "s.json"), dir / "file" / "out"), "--out " + (dir / "file" / "out").string());
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolder, FailedRunLeavesTheEarlierOutputExactlyAsItWas) {
  earlier_output(dir / "out", small_spec(R"("stl")", kSmallFigure));
  const fs::path bad = write("bad.json", kBadSpec);
  const auto before = snapshot(dir);
  expect_fault(run(q(bad), dir / "out"), 2, "formts: unknown key");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolder, FailedRunRemovesTheFoldersItMade) {
  const fs::path bad = write("bad.json", kBadSpec);
  const auto before = snapshot(dir);
  expect_fault(run(q(bad), dir / "a" / "b" / "out"), 2, "formts: unknown key");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolder, FailedRunLeavesAnEmptyDirEmpty) {
  fs::create_directories(dir / "out");
  expect_fault(run(q(write("bad.json", kBadSpec)), dir / "out"), 2, "formts");
  EXPECT_TRUE(fs::is_empty(dir / "out"));
}

TEST_F(OutputFolder, StaleStagingOfAKilledRunIsRemovedByTheNextRun) {
  earlier_output(dir / "out", small_spec());
  const auto before = snapshot(dir);
  write("out/.screwmesh-staging-1-2/tetrahedron.stl", "half");
  write("out/.screwmesh-staging-3-4/figures/x.png", "half");
  expect_fault(run(q(write("bad.json", kBadSpec)), dir / "out"), 2, "formts");
  fs::remove(dir / "bad.json");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolder, ACommitKilledWhileMovingTheOldOutputAsideIsUndone) {
  earlier_output(dir / "out", small_spec(R"("stl", "ply")"));
  const auto before = snapshot(dir);
  // killed in step 1: part of the old output aside, the new one still staged
  fs::create_directories(dir / "out" / ".screwmesh-replaced-7-7");
  fs::rename(dir / "out" / "tetrahedron.ply", dir / "out" / ".screwmesh-replaced-7-7" / "tetrahedron.ply");
  write("out/.screwmesh-staging-7-7/tetrahedron.obj", "new");
  expect_fault(run(q(write("bad.json", kBadSpec)), dir / "out"), 2, "formts");
  fs::remove(dir / "bad.json");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolder, ACommitKilledWhileMovingTheNewOutputInIsFinished) {
  earlier_output(dir / "new", small_spec(R"("obj")"));
  const auto expected = snapshot(dir / "new");
  earlier_output(dir / "out", small_spec(R"("stl", "ply")"));
  // killed in step 3: the old output aside, the new one half in DIR, half incoming
  fs::rename(dir / "out", dir / "old");
  fs::create_directories(dir / "out");
  fs::rename(dir / "old", dir / "out" / ".screwmesh-replaced-7-7");
  fs::rename(dir / "new", dir / "out" / ".screwmesh-incoming-7-7");
  fs::rename(dir / "out" / ".screwmesh-incoming-7-7" / "tetrahedron.obj", dir / "out" / "tetrahedron.obj");
  expect_fault(run(q(write("bad.json", kBadSpec)), dir / "out"), 2, "formts");
  EXPECT_EQ(snapshot(dir / "out"), expected);
}

class CommitFault : public OutputFolder, public ::testing::WithParamInterface<int> {};

// The K-th move of the commit fails (test hook): every move before it is undone.
TEST_P(CommitFault, FailingHalfWayLeavesDirAsItWas) {
  earlier_output(dir / "out", small_spec(R"("stl", "ply")", kSmallFigure));
  const fs::path spec = write("s.json", small_spec(R"("obj", "glb")", kSmallFigure));
  const auto before = snapshot(dir);
  const auto r = run(q(spec), dir / "out", "SCREWMESH_TEST_FAIL_COMMIT_STEP=" + std::to_string(GetParam()));
  expect_fault(r, 1, "cannot move the output into place");
  EXPECT_EQ(snapshot(dir), before);
  // and into an absent DIR: nothing is left, not even DIR
  const int fresh_step = std::min(GetParam(), 7);  // no old entries: 1 staging → incoming, 2-7 the new ones
  const auto r2 = run(q(spec), dir / "fresh" / "out", "SCREWMESH_TEST_FAIL_COMMIT_STEP=" + std::to_string(fresh_step));
  EXPECT_EQ(r2.exit_code, 1) << r2.err;
  EXPECT_FALSE(fs::exists(dir / "fresh"));
}

// 1-5: the old entries aside (figures, manifest, report, STL, PLY); 6: staging → incoming;
// 7-12: the new ones in (figures, manifest, report, glb, mtl, obj; 12 is the commit's last move).
INSTANTIATE_TEST_SUITE_P(Steps, CommitFault, ::testing::Values(1, 3, 5, 6, 7, 9, 12));

TEST_F(OutputFolder, SymlinkedDirOnAnotherFileSystemIsWrittenThrough) {
  // /dev/shm is a tmpfs: another file system than the scratch directory's, so a staging
  // folder beside the symlink would fail with EXDEV.
  const fs::path target = fs::path("/dev/shm") / ("screwmesh-" + std::to_string(::getpid()) + "-target");
  fs::remove_all(target);
  fs::create_directories(target);
  fs::create_directory_symlink(target, dir / "out");
  earlier_output(dir / "out", small_spec(R"("ply")"));
  const auto r = run(q(write("s.json", small_spec())), dir / "out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
  EXPECT_EQ(listed(target), std::set<std::string>{"tetrahedron.stl"});
  EXPECT_EQ(hidden_leftovers(target), std::vector<std::string>{});
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
  fs::remove_all(target);
}

// A user without write access (the tests may run as root, who has it everywhere).
const std::string kNobody = "setpriv --reuid=65534 --regid=65534 --clear-groups";

TEST_F(OutputFolder, ReadOnlyDirIsRefusedAndLeftAsItWas) {
  earlier_output(dir / "out", small_spec());
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  const auto before = snapshot(dir);
  const auto r = run(q(write("s.json", small_spec())), dir / "out", kNobody);
  fs::remove(dir / "s.json");
  expect_input_error(r, "--out " + (dir / "out").string() + ": cannot write here (Permission denied)");
  EXPECT_EQ(snapshot(dir), before);
}

class FileSizeLimit : public OutputFolder, public ::testing::WithParamInterface<std::string> {};

// `ulimit -f 8` (8 KiB) stops the writer of each format part way: the run fails naming the file.
TEST_P(FileSizeLimit, FailsTheRunAndLeavesTheEarlierOutput) {
  earlier_output(dir / "out", small_spec());
  const std::string cylindroid = R"({"formats": [")" + GetParam() + R"("], "solids": ["cylindroid"], "task": {"screws": [
    {"direction": [0,0,1], "point": [0,0,0], "pitch": 0.2}, {"direction": [1,0,0], "point": [0,0,1], "pitch": -0.3}]}})";
  const fs::path spec = write("big.json", cylindroid);
  const auto before = snapshot(dir);
  const auto r = run(q(spec), dir / "out", "ulimit -f 8;");
  expect_fault(r, 1, (dir / "out" / "cylindroid").string());
  EXPECT_NE(r.err.find("large"), std::string::npos) << r.err;  // "File too large"
  EXPECT_EQ(snapshot(dir), before);
}

INSTANTIATE_TEST_SUITE_P(Formats, FileSizeLimit, ::testing::Values("stl", "stl-ascii", "obj", "ply", "glb", "3mf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return "f" + n;
                         });

TEST_F(OutputFolder, FileSizeLimitOnAFigureFailsTheRun) {
  // 1600 × 1200: a PNG of some 45 KB, over the 16 KB limit (at 400 × 300 it is 6 KB, and the run
  // would fail later, on report.html's 640 KB three.js bundle)
  const auto r = run(q(write("s.json", small_spec(R"("stl")",
                                                  R"([{"name": "f", "preset": "parts", "width": 1600, "height": 1200}])"))),
                     dir / "out", "ulimit -f 16;");
  expect_fault(r, 1, (dir / "out" / "figures" / "f.png").string());
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace screwmesh::test

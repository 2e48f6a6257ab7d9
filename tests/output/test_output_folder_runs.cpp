// docs/cli.md, "The output folder" while runs are under way: signals undo a run, the lock refuses a
// second run on DIR, a killed run's worker dies with it, batches keep to distinct folders
// inside DIR. What DIR may hold and failed writes: test_output_folder.cpp.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/file.h>

#include "screwmesh/output/batch_folders.h"
#include "output_folder_fixture.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class OutputFolderRuns : public OutputFolderTest {
 protected:
  // Starts `run SPEC --out OUT` and waits until it works in OUT's staging folder.
  std::unique_ptr<RunProcess> start(const fs::path& spec, const fs::path& out) {
    auto p = std::make_unique<RunProcess>(std::vector<std::string>{"run", spec.string(), "--out", out.string()},
                                          dir.parent_path() / (dir.filename().string() + "-log"));
    EXPECT_TRUE(wait_for_staging(out)) << slurp(p->err_log);
    return p;
  }
};

struct Interrupt {
  const char* name;
  int signal;
};

class Interrupted : public OutputFolderRuns, public ::testing::WithParamInterface<Interrupt> {};

// A signal while the run renders: exit 128 + signal, one line, DIR as it was, no staging.
TEST_P(Interrupted, FreshDirIsGoneAgain) {
  const fs::path spec = write("slow.json", small_spec(R"("stl")", kSlowFigure));
  const auto before = snapshot(dir);
  auto p = start(spec, dir / "a" / "out");
  ::kill(p->pid, GetParam().signal);
  const int code = p->wait();
  EXPECT_EQ(code, 128 + GetParam().signal);
  expect_fault({code, "", p->err()}, 128 + GetParam().signal, std::string("interrupted by ") + GetParam().name);
  EXPECT_EQ(snapshot(dir), before);  // "a" and "a/out" it made are gone too
}

TEST_P(Interrupted, EarlierOutputStaysAsItWas) {
  earlier_output(dir / "out", small_spec(R"("ply")", kSmallFigure));
  const fs::path spec = write("slow.json", small_spec(R"("stl")", kSlowFigure));
  const auto before = snapshot(dir);
  auto p = start(spec, dir / "out");
  ::kill(p->pid, GetParam().signal);
  EXPECT_EQ(p->wait(), 128 + GetParam().signal);
  EXPECT_EQ(snapshot(dir), before);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupted,
                         ::testing::Values(Interrupt{"SIGINT", SIGINT}, Interrupt{"SIGTERM", SIGTERM},
                                           Interrupt{"SIGHUP", SIGHUP}, Interrupt{"SIGPIPE", SIGPIPE}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(OutputFolderRuns, InterruptedBatchLeavesEveryFolderAsItWas) {
  const fs::path quick = write("quick.json", small_spec()), slow = write("slow.json", small_spec());
  ASSERT_EQ(run(q(quick) + " " + q(slow), dir / "out").exit_code, 0);
  write("slow.json", small_spec(R"("stl")", kSlowFigure));
  const auto before = snapshot(dir);
  auto p = std::make_unique<RunProcess>(
      std::vector<std::string>{"run", quick.string(), slow.string(), "--out", (dir / "out").string()}, dir.string() + "-log");
  ASSERT_TRUE(wait_for_staging(dir / "out"));
  // until the quick job is done (its manifest written in the staging folder)
  const fs::path staged = entries_starting(dir / "out", ".screwmesh-staging-").at(0) / "quick" / "manifest.json";
  for (int i = 0; i < 6000 && !fs::exists(staged); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(staged));
  ::kill(p->pid, SIGTERM);
  EXPECT_EQ(p->wait(), 128 + SIGTERM);
  EXPECT_EQ(snapshot(dir), before);  // not even the quick job's folder, finished long before
}

TEST_F(OutputFolderRuns, AWorkerThatDiesIsAFaultAndDirStaysAsItWas) {
  earlier_output(dir / "out", small_spec());
  const fs::path spec = write("slow.json", small_spec(R"("stl")", kSlowFigure));
  const auto before = snapshot(dir);
  auto p = start(spec, dir / "out");
  const pid_t worker = p->child();
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGKILL);
  const int code = p->wait();
  expect_fault({code, "", p->err()}, 1, "worker process died of signal 9");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolderRuns, ARunKilledOutrightTakesItsWorkerAlongAndTheNextRunCleansUp) {
  earlier_output(dir / "out", small_spec());
  const fs::path spec = write("slow.json", small_spec(R"("stl")", kSlowFigure));
  const auto before = snapshot(dir);
  auto p = start(spec, dir / "out");
  const pid_t worker = p->child();
  ASSERT_GT(worker, 0);
  ::kill(p->pid, SIGKILL);
  p->wait();
  // PR_SET_PDEATHSIG: the worker goes too, so nothing writes into DIR any more.
  bool gone = false;
  for (int i = 0; i < 6000 && !gone; ++i) {
    const std::string stat = slurp("/proc/" + std::to_string(worker) + "/stat");
    gone = stat.empty() || stat.find(") Z") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone);
  EXPECT_FALSE(entries_starting(dir / "out", ".screwmesh-staging-").empty());  // SIGKILL: no clean-up
  const fs::path bad = write("bad.json", kBadSpec);
  expect_fault(run(q(bad), dir / "out"), 2, "formts");
  fs::remove(bad);
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolderRuns, ASecondRunOnALockedDirIsRefusedAndTheFirstIsWhole) {
  const fs::path medium = write("medium.json", small_spec(R"("stl")", kMediumFigure));
  auto first = start(medium, dir / "out");
  const auto second = run(q(write("s.json", small_spec(R"("ply")"))), dir / "out");
  expect_input_error(second, "--out " + (dir / "out").string() + ": another screwmesh run is writing here (process " +
                                 std::to_string(first->pid) + ")");
  EXPECT_EQ(first->wait(), 0) << first->err();
  const json m = json::parse(slurp(dir / "out" / "manifest.json"));
  EXPECT_EQ(m["outputs"][0]["path"], "tetrahedron.stl");
  EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "m.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "tetrahedron.ply"));
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

TEST_F(OutputFolderRuns, AUserFilePutIntoDirWhileTheRunWorksIsNotReplaced) {
  earlier_output(dir / "out", small_spec());
  const fs::path medium = write("medium.json", small_spec(R"("stl")", kMediumFigure));
  auto before = snapshot(dir);
  auto p = start(medium, dir / "out");
  write("out/notes.txt", "mine");
  const int code = p->wait();
  expect_fault({code, "", p->err()}, 2, "notes.txt: not part of the earlier screwmesh output (its manifest.json does "
                                        "not list it) (put there while the run worked); nothing was changed");
  before["out/notes.txt"] = "mine";
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolderRuns, ALockHeldByAnotherProcessRefusesTheRun) {
  fs::create_directories(dir / "out");
  const int fd = ::open((dir / "out" / ".screwmesh-lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const auto before = snapshot(dir);
  expect_input_error(run(q(write("s.json", small_spec())), dir / "out"), "another screwmesh run is writing here");
  fs::remove(dir / "s.json");
  EXPECT_EQ(snapshot(dir), before);
  ::close(fd);
}

TEST_F(OutputFolderRuns, AStaleLockFileWithoutHolderIsTakenAndRemoved) {
  earlier_output(dir / "out", small_spec());
  write("out/.screwmesh-lock", "12345");
  ASSERT_EQ(run(q(write("s.json", small_spec(R"("ply")"))), dir / "out").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "out" / "tetrahedron.ply"));
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

// Two runs started together on one fresh DIR, again and again: each ends 0 or refused (2), and
// DIR holds exactly one run's whole output — the STL one or the PLY one, never a mix.
TEST_F(OutputFolderRuns, TwoRunsAtOnceNeverMix) {
  const fs::path stl = write("stl.json", small_spec(R"("stl")")), ply = write("ply.json", small_spec(R"("ply")"));
  for (int round = 0; round < 6; ++round) {
    const fs::path out = dir / ("out-" + std::to_string(round));
    RunProcess a({"run", stl.string(), "--out", out.string()}, dir / "a"), b({"run", ply.string(), "--out", out.string()}, dir / "b");
    const int ca = a.wait(), cb = b.wait();
    EXPECT_TRUE((ca == 0 || ca == 2) && (cb == 0 || cb == 2) && (ca == 0 || cb == 0)) << ca << " " << cb;
    std::set<std::string> names;
    for (const auto& [rel, what] : snapshot(out))
      if (rel != "report.html" && !rel.starts_with("report-assets")) names.insert(rel);  // the same in both
    const std::set<std::string> stl_only{"manifest.json", "report.json", "tetrahedron.stl"},
        ply_only{"manifest.json", "report.json", "tetrahedron.ply"};
    EXPECT_TRUE(names == stl_only || names == ply_only) << ::testing::PrintToString(names);
  }
}

// A batch's folders: plain names, distinct, all inside DIR (unit, on batch_folders).
TEST(BatchFolders, NamesAreDistinctPlainAndNeverLeaveDir) {
  using output::batch_folders;
  EXPECT_EQ(batch_folders({"a/x.json", "b/x.json", "x-2.json"}), (std::vector<std::string>{"x", "x-3", "x-2"}));
  EXPECT_EQ(batch_folders({"x.json", "x.json", "x.json"}), (std::vector<std::string>{"x", "x-2", "x-3"}));
  EXPECT_EQ(batch_folders({"...json", "..json", ".json", "-"}), (std::vector<std::string>{"__", "_", "_json", "stdin"}));
  EXPECT_EQ(batch_folders({"a b/é ü.json", "/", "c/..", "x..json"}), (std::vector<std::string>{"_____", "spec", "__", "x_"}));
  EXPECT_EQ(batch_folders({"x.y.json"}), std::vector<std::string>{"x.y"});
  EXPECT_EQ(batch_folders({std::string(300, 'a') + ".json"})[0].size(), 64u);
}

TEST_F(OutputFolderRuns, BatchOfLikeNamedSpecsWritesOneFolderEachInsideDir) {
  const std::string s = small_spec();
  const std::vector<fs::path> specs = {write("a/x.json", s), write("b/x.json", s), write("x-2.json", s), write("...json", s),
                                       write("c/../d/../x.json", s)};
  std::string args;
  for (const fs::path& p : specs) args += q(p) + " ";
  const auto before_parent = snapshot(dir);
  const auto r = run(args, dir / "out" / "batch");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> outs;
  const json summary = json::parse(r.out);
  for (const json& job : summary["jobs"]) outs.insert(job["out"].get<std::string>());
  const fs::path b = dir / "out" / "batch";
  EXPECT_EQ(outs, (std::set<std::string>{(b / "x").string(), (b / "x-3").string(), (b / "x-2").string(),
                                        (b / "__").string(), (b / "x-4").string()}));
  for (const std::string& o : outs) EXPECT_TRUE(fs::is_regular_file(fs::path(o) / "manifest.json")) << o;
  // nothing written anywhere but under DIR
  for (const auto& [rel, what] : snapshot(dir)) {
    if (rel.rfind("out", 0) != 0) {
      EXPECT_TRUE(before_parent.count(rel)) << rel;
    }
  }
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

TEST_F(OutputFolderRuns, BatchSpecFromStandardInputHasItsOwnFolder) {
  const auto r = run_cli("run - " + q(write("stdin.json", small_spec())) + " --out " + q(dir / "out"), small_spec(R"("ply")"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "stdin" / "tetrahedron.ply"));
  EXPECT_TRUE(fs::exists(dir / "out" / "stdin-2" / "tetrahedron.stl"));
}

TEST_F(OutputFolderRuns, BatchReplacesItsOwnFoldersAndKeepsTheOthers) {
  const fs::path a = write("a.json", small_spec()), b = write("b.json", small_spec());
  ASSERT_EQ(run(q(a) + " " + q(b), dir / "out").exit_code, 0);
  const auto kept = snapshot(dir / "out" / "b");
  write("a.json", small_spec(R"("ply")"));
  const fs::path c = write("c.json", small_spec());
  ASSERT_EQ(run(q(a) + " " + q(c), dir / "out").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "out" / "a" / "tetrahedron.ply"));
  EXPECT_FALSE(fs::exists(dir / "out" / "a" / "tetrahedron.stl"));  // a's folder replaced whole
  EXPECT_EQ(snapshot(dir / "out" / "b"), kept);
  EXPECT_TRUE(fs::exists(dir / "out" / "c" / "manifest.json"));
}

TEST_F(OutputFolderRuns, BatchJobThatFailsKeepsItsEarlierFolder) {
  const fs::path good = write("good.json", small_spec()), flaky = write("flaky.json", small_spec());
  ASSERT_EQ(run(q(good) + " " + q(flaky), dir / "out").exit_code, 0);
  const auto kept = snapshot(dir / "out" / "flaky");
  write("good.json", small_spec(R"("ply")"));
  write("flaky.json", kBadSpec);
  const auto r = run(q(good) + " " + q(flaky), dir / "out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(fs::exists(dir / "out" / "good" / "tetrahedron.ply"));
  EXPECT_EQ(snapshot(dir / "out" / "flaky"), kept);
  EXPECT_EQ(hidden_leftovers(dir), std::vector<std::string>{});
}

TEST_F(OutputFolderRuns, BatchIntoADirWithUserFilesIsRefused) {
  write("out/notes.txt", "mine");
  write("out/x/report.json", "{}");
  const auto before = snapshot(dir);
  const std::string args = q(dir / "x.json") + " " + q(dir / "y.json");
  expect_input_error(run(args, dir / "out"), "notes.txt: not the folder of an earlier screwmesh batch job");
  fs::remove(dir / "out" / "notes.txt");
  expect_input_error(run(args, dir / "out"), "x: not from an earlier screwmesh run (there is no x/manifest.json)");
  write("out/notes.txt", "mine");
  EXPECT_EQ(snapshot(dir), before);
}

TEST_F(OutputFolderRuns, ASingleRunDirAndABatchDirAreNotMistakenForEachOther) {
  earlier_output(dir / "single", small_spec());
  const fs::path a = write("a.json", small_spec()), b = write("b.json", small_spec());
  expect_input_error(run(q(a) + " " + q(b), dir / "single"), "manifest.json: not the folder of an earlier");
  ASSERT_EQ(run(q(a) + " " + q(b), dir / "batch").exit_code, 0);
  expect_input_error(run(q(a), dir / "batch"), "a: not from an earlier screwmesh run (there is no manifest.json)");
}

}  // namespace
}  // namespace screwmesh::test

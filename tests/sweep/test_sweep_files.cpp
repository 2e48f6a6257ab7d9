// The lines of a sweep (screwmesh/sweep/: sweep_lines.h, sweep_stream.h, sweep_results.h): a bad line is a
// result with its error, shards merged are the bytes of one run, a rerun resumes after the last
// complete result, and the summary counts what the results hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/core/error.h"
#include "screwmesh/sweep/sweep_results.h"
#include "screwmesh/sweep/sweep_stream.h"

namespace screwmesh::sweep {
namespace {

namespace fs = std::filesystem;

std::string random_tasks(std::uint64_t n) {
  std::string out;
  for (std::uint64_t i = 0; i < n; ++i) out += random_task_line(3, i) + "\n";
  return out;
}

std::string swept(const std::string& tasks, const SweepRun& run, const SweepResume& resume = {}) {
  std::istringstream in(tasks);
  std::ostringstream out;
  run_sweep(in, out, run, resume, 16);
  return out.str();
}

json result_of(const std::string& line, std::uint64_t n = 1) {
  const auto r = sweep_result_line(line, n, {});
  if (!r) return nullptr;
  return json::parse(*r);
}

TEST(SweepLines, ABadLineIsAResultWithItsErrorNamingTheField) {
  EXPECT_EQ(result_of("{oops")["error"], "not JSON");
  EXPECT_TRUE(result_of("{oops")["id"].is_null());
  EXPECT_EQ(result_of(R"({"id": "a", "relative_screw": []})")["error"],
            "relative_screw: unknown key (did you mean \"relative_screws\"?)");
  EXPECT_EQ(result_of(R"({"relative_screws": []})")["error"], "id: missing");
  const json r = result_of(R"({"id": "p", "positions": [1, 2]})");
  EXPECT_EQ(r["id"], "p");
  EXPECT_EQ(r["error"].get<std::string>().rfind("positions", 0), 0u) << r["error"];
  EXPECT_TRUE(r["full_turn"].is_null());
  const std::string task = random_task_line(3, 0);
  const json bad_option = result_of(task.substr(0, task.size() - 1) + R"(, "clearance_mm": -1})");
  EXPECT_EQ(bad_option["error"], "clearance_mm: must be positive");
  EXPECT_FALSE(sweep_result_line("   \r", 1, {}));  // a blank line is no task
}

TEST(SweepLines, ATaskLinesResultHoldsItsNumbersAndNoClock) {
  const json r = result_of(random_task_line(3, 5), 6);
  EXPECT_EQ(r["line"], 6);
  EXPECT_EQ(r["id"], "s3-5");
  EXPECT_TRUE(r["error"].is_null());
  EXPECT_EQ(r["what"], "synth");
  EXPECT_NEAR(r["angles_deg"][0].get<double>(), pipeline::random_sweep_task(3, 5).angle12_deg, 1e-9);
  EXPECT_GT(r["bennett"]["r"].get<double>(), 0.0);
  EXPECT_FALSE(r.contains("seconds"));
  SweepRun timed;
  timed.timed = true;
  EXPECT_TRUE(json::parse(*sweep_result_line(random_task_line(3, 5), 6, timed)).contains("seconds"));
}

TEST(SweepStream, FourShardsMergedAreTheBytesOfOneRun) {
  const std::string tasks = random_tasks(300) + "not json\n\n" + random_task_line(4, 0) + "\n";
  const std::string whole = swept(tasks, {});
  EXPECT_EQ(std::count(whole.begin(), whole.end(), '\n'), 302);
  const fs::path dir = fs::temp_directory_path() / ("screwmesh-sweep-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::string> shards;
  std::size_t lines = 0;
  for (int k = 1; k <= 4; ++k) {
    SweepRun run;
    run.shard = {k, 4};
    const std::string part = swept(tasks, run);
    lines += std::count(part.begin(), part.end(), '\n');
    shards.push_back((dir / ("shard-" + std::to_string(k))).string());
    std::ofstream(shards.back(), std::ios::binary) << part;
  }
  EXPECT_EQ(lines, 302u);
  std::ostringstream merged;
  merge_sweep_results({shards[2], shards[0], shards[3], shards[1], shards[1]}, merged);  // any order, twice
  EXPECT_EQ(merged.str(), whole);
  std::ofstream(shards[0], std::ios::app) << whole.substr(0, whole.find('\n') + 1);  // out of order
  std::ostringstream ignored;
  EXPECT_THROW(merge_sweep_results(shards, ignored), core::InputError);
  fs::remove_all(dir);
}

TEST(SweepStream, ARerunResumesAfterTheLastCompleteResult) {
  const std::string tasks = random_tasks(120);
  const std::string whole = swept(tasks, {});
  const fs::path path = fs::temp_directory_path() / ("screwmesh-resume-" + std::to_string(::getpid()) + ".jsonl");
  std::size_t cut = 0;
  for (int i = 0; i < 50; ++i) cut = whole.find('\n', cut) + 1;
  std::ofstream(path, std::ios::binary) << whole.substr(0, cut + 40);  // 50 results and a torn one
  const SweepResume resume = resume_point(path, {});
  EXPECT_EQ(resume.after_line, 50u);
  EXPECT_EQ(resume.id, "s3-49");
  EXPECT_EQ(fs::file_size(path), cut);  // the torn line cut off
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    std::istringstream in(tasks);
    const SweepCounts c = run_sweep(in, out, {}, resume);
    EXPECT_EQ(c.results, 70u);
  }
  std::ifstream back(path, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(back), {}), whole);
  // Another task file, or another --what, is not resumed.
  EXPECT_THROW(swept(random_tasks(10), {}, resume_point(path, {})), core::InputError);
  SweepRun design;
  design.what = pipeline::SweepWhat::design;
  EXPECT_THROW(resume_point(path, design), core::InputError);
  fs::remove(path);
}

TEST(SweepStream, ALineTooLongIsAResultWithItsErrorAndTheSweepGoesOn) {
  const std::string tasks = "{\"id\": \"" + std::string(kMaxTaskLineBytes, 'x') + "\"}\n" + random_task_line(3, 1) + "\n";
  const std::string out = swept(tasks, {});
  std::istringstream lines(out);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(json::parse(first)["error"], "line longer than 1048576 bytes");
  EXPECT_EQ(json::parse(second)["id"], "s3-1");
}

TEST(SweepResults, TheSummaryCountsWhatTheResultsHold) {
  std::istringstream results(
      R"({"line":1,"what":"design","error":null,"full_turn":true,"min_clearance_mm":0.82,"print":null})" "\n"
      R"({"line":2,"what":"design","error":null,"full_turn":false,"min_clearance_mm":0.31,"print":null})" "\n"
      R"({"line":3,"what":"design","error":"relative_screws: bad","full_turn":null,"min_clearance_mm":null})" "\n"
      R"({"line":4,"what":"print","error":null,"full_turn":true,"min_clearance_mm":0.85,"print":{"written":false}})" "\n");
  const json s = sweep_summary(results);
  EXPECT_EQ(s["results"], 4);
  EXPECT_EQ(s["errors"], 1);
  EXPECT_EQ(s["by_what"]["design"], 3);
  EXPECT_EQ(s["designed"], 3);
  EXPECT_EQ(s["full_turn"], 2);
  EXPECT_NEAR(s["full_turn_fraction"].get<double>(), 2.0 / 3.0, 1e-15);
  EXPECT_EQ(s["printed"], 1);
  EXPECT_EQ(s["print_free_fraction"], 0.0);
  EXPECT_EQ(s["min_clearance_mm"]["min"], 0.31);
  EXPECT_EQ(s["min_clearance_mm"]["max"], 0.85);
  ASSERT_EQ(s["min_clearance_histogram"].size(), 2u);  // [0.3, 0.4) once, [0.8, 0.9) twice
  EXPECT_EQ(s["min_clearance_histogram"][1]["count"], 2);
}

}  // namespace
}  // namespace screwmesh::sweep

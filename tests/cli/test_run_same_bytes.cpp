// Same spec, same bytes (issue 13): every file a run writes — meshes in every format, figures,
// report.json, manifest.json — is byte for byte the same from run to run, on 1 or 2 TBB threads
// (--threads) and alone or in a batch of several jobs at once (--jobs 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "cli_runner.h"
#include "run_samples.h"
#include "scratch_dir.h"

namespace screwmesh::test {
namespace {

namespace fs = std::filesystem;

// Every regular file under dir, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

void expect_same_tree(const fs::path& a, const fs::path& b) {
  const auto ta = tree(a), tb = tree(b);
  ASSERT_FALSE(ta.empty()) << a;
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, bytes] : ta) names_a.push_back(name);
  for (const auto& [name, bytes] : tb) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b) << a << " and " << b << " hold different files";
  for (const auto& [name, bytes] : ta) EXPECT_TRUE(bytes == tb.at(name)) << name << " differs: " << a << " / " << b;
}

class RunSameBytes : public ScratchDir {};

TEST_F(RunSameBytes, EverySampleWritesTheSameBytesOnOneOrTwoThreadsAloneOrInABatch) {
  const auto samples = run_samples();
  ASSERT_GE(samples.size(), 4u);
  std::string batch;
  for (const fs::path& s : samples) {
    SCOPED_TRACE(s.filename().string());
    const fs::path one = dir / ("one-" + s.stem().string()), two = dir / ("two-" + s.stem().string());
    const auto r1 = run_cli("run '" + s.string() + "' --threads 1 --out '" + one.string() + "'");
    ASSERT_EQ(r1.exit_code, 0) << r1.err;
    // Alone on two threads: the default sample only, to keep the suite's time; the batch below
    // runs every sample on two threads too.
    if (s.stem() == "default") {
      const auto r2 = run_cli("run '" + s.string() + "' --threads 2 --out '" + two.string() + "'");
      ASSERT_EQ(r2.exit_code, 0) << r2.err;
      expect_same_tree(one, two);
    }
    batch += " '" + s.string() + "'";
  }
  // All samples at once, two jobs in flight on two threads: one folder each, named after the spec.
  const auto rb = run_cli("run" + batch + " --jobs 2 --threads 2 --out '" + (dir / "batch").string() + "'");
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  for (const fs::path& s : samples) expect_same_tree(dir / ("one-" + s.stem().string()), dir / "batch" / s.stem());
}

}  // namespace
}  // namespace screwmesh::test

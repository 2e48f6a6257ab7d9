#include "screwmesh/sweep/sweep_results.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <memory>
#include <ostream>

#include "screwmesh/core/error.h"
#include "screwmesh/sweep/sweep_stream.h"

namespace screwmesh::sweep {

using spec::index_path;

namespace {

// One input of the merge, at its current line.
struct MergeInput {
  std::string name;  // RESULTS[i], for messages
  std::unique_ptr<std::ifstream> in;
  std::string text;
  std::uint64_t line = 0;
  bool done = false;

  void advance() {
    const std::uint64_t previous = line;
    bool too_long = false;
    while (read_bounded_line(*in, text, too_long, 4 * kMaxTaskLineBytes)) {
      if (text.empty()) continue;
      const json r = json::parse(text, nullptr, false);
      if (too_long || !r.is_object() || !r.contains("line") || !r["line"].is_number_unsigned())
        throw core::InputError(name, "a line that is not a sweep result, after line " + std::to_string(previous));
      line = r["line"].get<std::uint64_t>();
      if (line <= previous && previous != 0)
        throw core::InputError(name, "out of order: line " + std::to_string(line) + " after " + std::to_string(previous));
      return;
    }
    done = true;
  }
};

}  // namespace

void merge_sweep_results(const std::vector<std::string>& paths, std::ostream& out) {
  std::vector<MergeInput> inputs(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    inputs[i].name = index_path("RESULTS", i);
    inputs[i].in = std::make_unique<std::ifstream>(paths[i], std::ios::binary);
    if (!*inputs[i].in) throw core::InputError(inputs[i].name, "cannot be read: " + paths[i]);
    inputs[i].advance();
  }
  std::uint64_t last = 0;
  std::string last_text;
  for (;;) {
    MergeInput* next = nullptr;
    for (MergeInput& m : inputs)
      if (!m.done && (!next || m.line < next->line)) next = &m;
    if (!next) break;
    if (next->line == last && last != 0) {
      if (next->text != last_text)
        throw core::InputError(next->name, "line " + std::to_string(last) + " differs from another file's result for it");
    } else {
      out << next->text << '\n';
      last = next->line;
      last_text = next->text;
    }
    next->advance();
  }
  out.flush();
}

namespace {

constexpr double kBin = 0.1;  // mm, the clearance histogram's bins
constexpr int kBins = 30;     // [0, 3) mm, and one bin for 3 mm and more

// A running count of values: min, mean, max.
struct Spread {
  std::uint64_t n = 0;
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void add(double x) { ++n, sum += x, lo = std::min(lo, x), hi = std::max(hi, x); }
  json to_json() const {
    if (n == 0) return {{"count", 0}};
    return {{"count", n}, {"min", lo}, {"mean", sum / double(n)}, {"max", hi}};
  }
};

double fraction(std::uint64_t k, std::uint64_t n) { return n ? double(k) / double(n) : 0.0; }

}  // namespace

json sweep_summary(std::istream& results) {
  std::uint64_t count = 0, errors = 0, designed = 0, full = 0, printed = 0, print_free = 0;
  std::map<std::string, std::uint64_t> by_what;
  std::vector<std::uint64_t> bins(kBins + 1, 0);
  Spread clearance, seconds;
  std::string text;
  bool too_long = false;
  while (read_bounded_line(results, text, too_long, 4 * kMaxTaskLineBytes)) {
    if (text.empty()) continue;
    const json r = json::parse(text, nullptr, false);
    if (too_long || !r.is_object() || !r.contains("line"))
      throw core::InputError("RESULTS", "line " + std::to_string(count + 1) + " is not a sweep result");
    ++count;
    if (r.value("what", json()).is_string()) ++by_what[r["what"].get<std::string>()];
    if (!r.value("error", json()).is_null()) ++errors;
    if (r.value("full_turn", json()).is_boolean()) ++designed, full += r["full_turn"].get<bool>();
    if (const json c = r.value("min_clearance_mm", json()); c.is_number()) {
      const double x = c.get<double>();
      clearance.add(x);
      ++bins[std::size_t(std::clamp(int(std::floor(x / kBin)), 0, kBins))];
    }
    if (const json p = r.value("print", json()); p.is_object()) ++printed, print_free += p.value("written", false);
    if (const json s = r.value("seconds", json()); s.is_number()) seconds.add(s.get<double>());
  }
  json hist = json::array();
  for (int i = 0; i <= kBins; ++i)
    if (bins[i]) hist.push_back({{"from_mm", i * kBin}, {"to_mm", i < kBins ? json((i + 1) * kBin) : json(nullptr)}, {"count", bins[i]}});
  json out = {{"results", count},
              {"errors", errors},
              {"by_what", by_what},
              {"designed", designed},
              {"full_turn", full},
              {"full_turn_fraction", fraction(full, designed)},
              {"printed", printed},
              {"print_free", print_free},
              {"print_free_fraction", fraction(print_free, printed)},
              {"min_clearance_mm", clearance.to_json()},
              {"min_clearance_histogram", hist}};
  if (seconds.n) out["seconds"] = {{"total", seconds.sum}, {"mean", seconds.sum / double(seconds.n)}};
  return out;
}

}  // namespace screwmesh::sweep

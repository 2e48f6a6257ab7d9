#include "screwmesh/sweep/sweep_stream.h"

#include <algorithm>
#include <fstream>
#include <istream>
#include <ostream>
#include <vector>

#include <tbb/parallel_for.h>

#include "screwmesh/spec/json_io.h"
#include "screwmesh/core/error.h"

namespace screwmesh::sweep {

using nlohmann::json;

bool read_bounded_line(std::istream& in, std::string& line, bool& too_long, std::size_t max) {
  line.clear();
  too_long = false;
  std::streambuf* buf = in.rdbuf();
  bool any = false;
  for (int c = buf->sbumpc(); c != std::char_traits<char>::eof(); c = buf->sbumpc()) {
    any = true;
    if (c == '\n') return true;
    if (line.size() < max) line.push_back(char(c));
    else too_long = true;
  }
  in.setstate(std::ios::eofbit);
  return any;
}

namespace {

// The last complete line of the file (its bytes up to the newline), cutting a torn tail off.
std::string last_complete_line(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError("RESULTS", "cannot be read: " + path.string());
  const std::uintmax_t size = std::filesystem::file_size(path);
  // A result line is far shorter than a task line may be: the tail holds the last one whole.
  const std::uintmax_t tail = std::min<std::uintmax_t>(size, 4 * kMaxTaskLineBytes);
  std::string text(tail, '\0');
  in.seekg(std::streamoff(size - tail));
  in.read(text.data(), std::streamsize(tail));
  in.close();
  std::size_t end = text.rfind('\n');
  if (end == std::string::npos) end = 0;
  else end += 1;
  if (end != text.size()) std::filesystem::resize_file(path, size - tail + end);  // the torn line
  if (end == 0) {
    if (size > tail) throw core::InputError("RESULTS", "its last line is longer than a result: not a results file");
    return "";
  }
  const std::size_t start = text.rfind('\n', end - 2);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - 1 - (start == std::string::npos ? 0 : start + 1));
}

}  // namespace

SweepResume resume_point(const std::filesystem::path& path, const SweepRun& run) {
  if (!std::filesystem::exists(path) || std::filesystem::file_size(path) == 0) return {};
  const std::string last = last_complete_line(path);
  if (last.empty()) return {};
  const json r = json::parse(last, nullptr, false);
  if (!r.is_object() || !r.contains("line") || !r["line"].is_number_unsigned() || !r.contains("what"))
    throw core::InputError("RESULTS", "its last line is not a sweep result: " + path.string());
  if (r["what"] != pipeline::sweep_what_name(run.what))
    throw core::InputError("--what", "RESULTS holds results of --what " + r["what"].dump() + "; rerun with it, or give another --out");
  return {r["line"].get<std::uint64_t>(), r["id"].is_string() ? r["id"].get<std::string>() : ""};
}

namespace {

struct TaskLine {
  std::uint64_t number = 0;
  std::string text;
  bool too_long = false;
  std::optional<std::string> result;
};

// The batch's results, in parallel (each line's own; the pipeline nests its own parallelism).
void evaluate(std::vector<TaskLine>& batch, const SweepRun& run) {
  tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t i) {
    TaskLine& t = batch[i];
    t.result = t.too_long ? sweep_refused_line(t.number, run, "line longer than " + std::to_string(kMaxTaskLineBytes) + " bytes")
                          : sweep_result_line(t.text, t.number, run);
  });
}

void write(std::vector<TaskLine>& batch, std::ostream& out, SweepCounts& counts) {
  for (const TaskLine& t : batch) {
    if (!t.result) continue;
    out << *t.result << '\n';
    ++counts.results;
    if (t.result->find("\"error\":null") == std::string::npos) ++counts.errors;
  }
  out.flush();
  if (!out) throw core::OutputError("RESULTS: write failed");
  batch.clear();
}

}  // namespace

SweepCounts run_sweep(std::istream& tasks, std::ostream& results, const SweepRun& run, const SweepResume& resume,
                      std::size_t batch_size) {
  SweepCounts counts;
  std::vector<TaskLine> batch;
  TaskLine t;
  while (read_bounded_line(tasks, t.text, t.too_long)) {
    t.number = ++counts.lines;
    if (t.number < resume.after_line) continue;
    if (t.number == resume.after_line) {
      if (sweep_task_id(t.text) != resume.id)
        throw core::InputError("TASKS", "line " + std::to_string(t.number) + " is not task \"" + resume.id +
                                            "\" of the results being resumed: give the task file they were made from");
      continue;
    }
    batch.push_back(std::move(t));
    t = {};
    if (batch.size() == batch_size) evaluate(batch, run), write(batch, results, counts);
  }
  if (counts.lines < resume.after_line)
    throw core::InputError("TASKS", "has " + std::to_string(counts.lines) + " lines; the results being resumed reach line " +
                                        std::to_string(resume.after_line));
  evaluate(batch, run);
  write(batch, results, counts);
  return counts;
}

}  // namespace screwmesh::sweep

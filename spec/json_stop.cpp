#include "screwmesh/spec/json_stop.h"

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "screwmesh/spec/json_io.h"

namespace screwmesh::spec {

namespace {

// A SAX consumer that builds nothing and keeps only the path to the value being read: one frame
// per open object (its current key) or array (the index of its next element).
class PathTracker final : public nlohmann::json_sax<json> {
 public:
  JsonStop stop;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception&) override {
    stop = {path(), token};
    return false;
  }

 private:
  struct Frame {
    bool object;
    std::string key;       // an object's key being read
    std::size_t next = 0;  // an array's index of the element being read
  };
  std::vector<Frame> frames_;

  // The path of the value being read: each frame's key or index, outermost first.
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.object ? child_path(p, f.key) : index_path(p, f.next);
    return p;
  }
  // A value (scalar, or an object or array when it closes) is done: its array moves on.
  bool value() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().next;
    return true;
  }
  bool open(bool object) {
    frames_.push_back({object, "", 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
};

}  // namespace

JsonStop json_stop(const std::string& text) {
  PathTracker tracker;
  json::sax_parse(text, &tracker);
  return tracker.stop;
}

}  // namespace screwmesh::spec

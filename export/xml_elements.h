#pragma once
// Private to screwmesh_export: the elements of an XML text streamed through expat (the 3MF
// package's relationships and model part), without a DOM: the model may be hundreds of megabytes.
#include <optional>
#include <string>
#include <string_view>

namespace screwmesh::export_ {

// The attributes of one element as expat hands them over: values with entities and character
// references decoded.
class XmlAttributes {
 public:
  explicit XmlAttributes(const char** pairs) : pairs_(pairs) {}
  // The value of attribute `name` (as written, prefix included), nullopt when absent.
  std::optional<std::string_view> operator[](std::string_view name) const;

 private:
  const char** pairs_;  // name, value, name, value, …, nullptr
};

// What a caller does with each element, in document order. `name` is the local name (namespace
// prefix dropped). Either may throw: the parse stops and stream_xml rethrows.
class XmlHandler {
 public:
  virtual void start(std::string_view name, const XmlAttributes& attributes) = 0;
  virtual void end(std::string_view name) = 0;
  // Called after each element's start: false stops the parse there, a success (the caller has
  // what it wanted).
  virtual bool wants_more() const { return true; }

 protected:
  ~XmlHandler() = default;
};

// Streams `text` through expat into `handler`. Returns nullopt for a well-formed text (or one the
// handler stopped early), else why not, with its line: "cut off (the text is truncated)" when it
// ends inside a tag or an element, "line 3: mismatched tag", or "line 1: a DOCTYPE" (no entity is
// ever expanded: a DOCTYPE is refused before its declarations are read).
std::optional<std::string> stream_xml(std::string_view text, XmlHandler& handler);

}  // namespace screwmesh::export_

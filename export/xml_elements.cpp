#include "xml_elements.h"

#include <expat.h>

#include <algorithm>
#include <exception>
#include <memory>

namespace screwmesh::export_ {

std::optional<std::string_view> XmlAttributes::operator[](std::string_view name) const {
  for (const char** p = pairs_; *p; p += 2)
    if (name == p[0]) return std::string_view(p[1]);
  return std::nullopt;
}

namespace {

struct Session {
  XML_Parser parser;
  XmlHandler& handler;
  std::exception_ptr thrown;
  bool doctype = false, stopped = false;
};

std::string_view local_name(const char* name) {
  std::string_view n(name);
  if (const auto colon = n.find(':'); colon != std::string_view::npos) n.remove_prefix(colon + 1);
  return n;
}

// Stops the parse with what `call` threw kept for stream_xml to rethrow (no exception may cross expat's C frames).
template <class F>
void guarded(Session& s, F&& call) {
  try {
    call();
  } catch (...) {
    s.thrown = std::current_exception();
    XML_StopParser(s.parser, XML_FALSE);
  }
}

void XMLCALL on_start(void* data, const XML_Char* name, const XML_Char** attributes) {
  Session& s = *static_cast<Session*>(data);
  guarded(s, [&] {
    s.handler.start(local_name(name), XmlAttributes(attributes));
    if (!s.handler.wants_more()) {
      s.stopped = true;
      XML_StopParser(s.parser, XML_FALSE);
    }
  });
}

void XMLCALL on_end(void* data, const XML_Char* name) {
  Session& s = *static_cast<Session*>(data);
  guarded(s, [&] { s.handler.end(local_name(name)); });
}

void XMLCALL on_doctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  Session& s = *static_cast<Session*>(data);
  s.doctype = true;
  XML_StopParser(s.parser, XML_FALSE);
}

}  // namespace

std::optional<std::string> stream_xml(std::string_view text, XmlHandler& handler) {
  const std::unique_ptr<std::remove_pointer_t<XML_Parser>, decltype(&XML_ParserFree)> parser(
      XML_ParserCreate(nullptr), &XML_ParserFree);
  if (!parser) throw std::bad_alloc();
  Session s{parser.get(), handler, nullptr};
  XML_SetUserData(parser.get(), &s);
  XML_SetElementHandler(parser.get(), on_start, on_end);
  XML_SetStartDoctypeDeclHandler(parser.get(), on_doctype);
  // XML_Parse takes an int length: a text over 1 GiB goes in pieces.
  constexpr std::size_t kPiece = std::size_t(1) << 30;
  XML_Status status = XML_STATUS_OK;
  std::size_t at = 0;
  do {
    const std::size_t n = std::min(text.size() - at, kPiece);
    status = XML_Parse(parser.get(), text.data() + at, int(n), at + n == text.size());
    at += n;
  } while (status == XML_STATUS_OK && at < text.size());
  if (s.thrown) std::rethrow_exception(s.thrown);
  if (s.stopped) return std::nullopt;
  const std::string line = "line " + std::to_string(XML_GetCurrentLineNumber(parser.get())) + ": ";
  if (s.doctype) return line + "a DOCTYPE";
  if (status == XML_STATUS_OK) return std::nullopt;
  const XML_Error e = XML_GetErrorCode(parser.get());
  if (text.empty()) return std::string("no element (the text is empty)");
  if (e == XML_ERROR_UNCLOSED_TOKEN || e == XML_ERROR_NO_ELEMENTS || e == XML_ERROR_PARTIAL_CHAR)
    return std::string("cut off (the text is truncated)");
  return line + XML_ErrorString(e);
}

}  // namespace screwmesh::export_

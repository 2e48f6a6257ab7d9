#include "xml_tags.h"

#include <charconv>

namespace screwmesh::export_ {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// End (one past '>') of the tag that opens at text[open] ('<'), quotes respected; npos if cut off.
std::size_t tag_end(std::string_view text, std::size_t open) {
  char quote = 0;
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (quote) quote = text[i] == quote ? 0 : quote;
    else if (text[i] == '"' || text[i] == '\'') quote = text[i];
    else if (text[i] == '>') return i + 1;
  }
  return std::string_view::npos;
}

std::string_view local_name(std::string_view tag) {
  std::size_t start = tag.size() > 1 && tag[1] == '/' ? 2 : 1, end = start;
  while (end < tag.size() && !is_space(tag[end]) && tag[end] != '>' && tag[end] != '/') ++end;
  std::string_view name = tag.substr(start, end - start);
  if (const auto colon = name.find(':'); colon != std::string_view::npos) name.remove_prefix(colon + 1);
  return name;
}

void append_utf8(std::string& out, unsigned long c) {
  if (c < 0x80) out += char(c);
  else if (c < 0x800) out += char(0xC0 | (c >> 6)), out += char(0x80 | (c & 0x3F));
  else if (c < 0x10000) out += char(0xE0 | (c >> 12)), out += char(0x80 | ((c >> 6) & 0x3F)), out += char(0x80 | (c & 0x3F));
  else
    out += char(0xF0 | ((c >> 18) & 0x07)), out += char(0x80 | ((c >> 12) & 0x3F)), out += char(0x80 | ((c >> 6) & 0x3F)),
        out += char(0x80 | (c & 0x3F));
}

}  // namespace

std::optional<XmlTag> next_tag(std::string_view text, std::size_t& at, bool* cut_off) {
  static constexpr std::pair<std::string_view, std::string_view> kSkipped[] = {
      {"<!--", "-->"}, {"<![CDATA[", "]]>"}, {"<?", "?>"}};
  for (std::size_t open = text.find('<', at); open != std::string_view::npos; open = text.find('<', at)) {
    bool skipped = false;
    for (const auto& [start, stop] : kSkipped)
      if (text.substr(open, start.size()) == start) {
        const std::size_t close = text.find(stop, open + start.size());
        if (close == std::string_view::npos) break;
        at = close + stop.size();
        skipped = true;
        break;
      }
    if (skipped) continue;
    const std::size_t end = tag_end(text, open);
    if (end == std::string_view::npos) break;
    at = end;
    const std::string_view t = text.substr(open, end - open);
    if (t.size() > 1 && t[1] == '!') continue;  // <!DOCTYPE ...>: entities are not expanded
    return XmlTag{t, local_name(t), t[1] == '/', t.size() >= 2 && t[t.size() - 2] == '/'};
  }
  if (cut_off) *cut_off = text.find('<', at) != std::string_view::npos;
  at = text.size();
  return std::nullopt;
}

std::optional<std::string_view> xml_attribute(std::string_view tag, std::string_view name) {
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
    if (at == 0 || !is_space(tag[at - 1])) continue;
    std::size_t i = at + name.size();
    while (i < tag.size() && is_space(tag[i])) ++i;
    if (i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && is_space(tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const std::size_t close = tag.find(tag[i], i + 1);
    if (close == std::string_view::npos) return std::nullopt;
    return tag.substr(i + 1, close - i - 1);
  }
  return std::nullopt;
}

std::string xml_decoded(std::string_view value) {
  static constexpr std::pair<std::string_view, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < value.size();) {
    bool done = false;
    for (const auto& [entity, c] : kEntities)
      if (value.substr(i, entity.size()) == entity) out += c, i += entity.size(), done = true;
    const std::size_t semi = value.find(';', i);
    if (!done && value.substr(i, 2) == "&#" && semi != std::string_view::npos) {
      const bool hex = value.substr(i, 3) == "&#x";
      unsigned long c = 0;
      const char* first = value.data() + i + (hex ? 3 : 2);
      const auto [end, ec] = std::from_chars(first, value.data() + semi, c, hex ? 16 : 10);
      if (ec == std::errc() && end == value.data() + semi && c > 0 && c <= 0x10FFFF) {
        append_utf8(out, c);
        i = semi + 1;
        done = true;
      }
    }
    if (!done) out += value[i++];
  }
  return out;
}

}  // namespace screwmesh::export_

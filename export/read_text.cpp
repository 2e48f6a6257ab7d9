#include "read_text.h"

#include <charconv>
#include <cmath>

namespace screwmesh::export_ {
namespace {

bool is_blank(char c, bool cross_lines) { return c == ' ' || c == '\t' || c == '\r' || (cross_lines && c == '\n'); }

}  // namespace

std::string_view next_word(std::string_view text, std::size_t& at, bool cross_lines) {
  while (at < text.size() && is_blank(text[at], cross_lines)) ++at;
  const std::size_t start = at;
  while (at < text.size() && !is_blank(text[at], true)) ++at;
  return text.substr(start, at - start);
}

std::string_view next_line(std::string_view text, std::size_t& at) {
  const std::size_t start = at;
  std::size_t end = text.find('\n', at);
  if (end == std::string_view::npos) end = text.size();
  at = end < text.size() ? end + 1 : end;
  std::string_view line = text.substr(start, end - start);
  if (line.ends_with('\r')) line.remove_suffix(1);
  return line;
}

std::optional<double> parse_float_number(std::string_view word) {
  if (word.starts_with('+')) word.remove_prefix(1);
  // from_chars reads "nan" and "inf" too: refuse words that do not start like a number.
  const std::size_t lead = word.starts_with('-') ? 1 : 0;  // a lone "-" has no digit after it
  const char c = word.size() > lead ? word[lead] : '\0';
  if (!(c >= '0' && c <= '9') && c != '.') return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  const float f = float(v);
  if (!std::isfinite(f)) return std::nullopt;
  return double(f);
}

std::optional<std::int64_t> parse_integer(std::string_view word) {
  if (word.starts_with('+')) word.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size() || word.empty()) return std::nullopt;
  return v;
}

}  // namespace screwmesh::export_

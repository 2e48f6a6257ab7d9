#include "screwmesh/report/html_text.h"

#include <cstdio>

#include <cctype>

namespace screwmesh::report {

using spec::dumped;

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array()) return dumped(v, -1);
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + (v[i].is_array() ? value_text(v[i]) : dumped(v[i], -1));
  return out + "]";
}

std::string url_path(const std::string& path) {
  static const char* const hex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string shown_text(const json& v, bool scientific) {
  if (v.is_number_float()) {
    // 29.999999999999993 → 30: ten significant digits are more than any figure of the papers has,
    // and drop the last bits of rounding; a residual is an order of magnitude (1.2e-15).
    char text[32];
    std::snprintf(text, sizeof text, scientific ? "%.1e" : "%.10g", v.get<double>());
    return text;
  }
  if (!v.is_array()) return value_text(v);
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + shown_text(v[i], scientific);
  return out + "]";
}

}  // namespace screwmesh::report

#include "millimetres_per_3mf_unit.h"

#include <array>
#include <memory>
#include <string>
#include <utility>

#include <zip.h>

#include "screwmesh/geom/input_error.h"

namespace screwmesh::io {
namespace {

// 3MF core specification 3.2: the package relationship that names the 3D model part.
constexpr std::string_view kModelRelationship = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";

using Archive = std::unique_ptr<zip_t, decltype(&zip_discard)>;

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

// The element name of a tag ("<m:model a='1'>" → "model", namespace prefix dropped).
std::string_view local_name(std::string_view tag) {
  std::size_t end = 1;
  while (end < tag.size() && !is_space(tag[end]) && tag[end] != '>' && tag[end] != '/') ++end;
  std::string_view name = tag.substr(1, end - 1);
  if (const auto colon = name.find(':'); colon != std::string_view::npos) name.remove_prefix(colon + 1);
  return name;
}

// The value of attribute `name` in a tag (no entity decoding: units and part names need none).
std::optional<std::string_view> attribute(std::string_view tag, std::string_view name) {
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

// Reads entry `name` of the archive, stopping once `enough(text so far)` holds; nullopt when
// the entry is missing or cannot be read.
template <class Enough>
std::optional<std::string> read_entry(zip_t* archive, const std::string& name, Enough enough) {
  zip_file_t* file = zip_fopen(archive, name.c_str(), ZIP_FL_NOCASE);
  if (!file) return std::nullopt;
  std::string text;
  std::array<char, 1 << 14> buffer;
  zip_int64_t got = 0;
  while (!enough(text) && (got = zip_fread(file, buffer.data(), buffer.size())) > 0)
    text.append(buffer.data(), std::size_t(got));
  zip_fclose(file);
  if (got < 0) return std::nullopt;
  return text;
}

// The zip entry name of the 3D model part: the target of the package's 3D model relationship.
std::string model_part_name(zip_t* archive) {
  const auto rels = read_entry(archive, "_rels/.rels", [](const std::string&) { return false; });
  if (rels) {
    const std::string_view text = *rels;
    for (std::size_t open = text.find('<'); open != std::string_view::npos; open = text.find('<', open + 1)) {
      const std::size_t end = tag_end(text, open);
      if (end == std::string_view::npos) break;
      const std::string_view tag = text.substr(open, end - open);
      if (local_name(tag) != "Relationship" || attribute(tag, "Type") != kModelRelationship) continue;
      if (const auto target = attribute(tag, "Target")) {
        std::string_view t = *target;
        while (t.starts_with('/')) t.remove_prefix(1);
        return std::string(t);
      }
    }
  }
  return "3D/3dmodel.model";
}

// The start tag of the document's root element, once text holds it whole; empty until then.
std::string_view root_tag(std::string_view text) {
  for (std::size_t open = text.find('<'); open != std::string_view::npos; open = text.find('<', open)) {
    if (text.substr(open, 4) == "<!--") {
      const std::size_t close = text.find("-->", open);
      if (close == std::string_view::npos) return {};
      open = close + 3;
      continue;
    }
    const std::size_t end = tag_end(text, open);
    if (end == std::string_view::npos) return {};
    if (text[open + 1] != '?' && text[open + 1] != '!') return text.substr(open, end - open);
    open = end;
  }
  return {};
}

}  // namespace

std::optional<double> millimetres_per_3mf_unit(std::string_view unit) {
  static constexpr std::pair<std::string_view, double> kUnits[] = {
      {"micron", 1e-3}, {"millimeter", 1.0}, {"centimeter", 10.0}, {"inch", 25.4}, {"foot", 304.8}, {"meter", 1000.0}};
  for (const auto& [name, mm] : kUnits)
    if (unit == name) return mm;
  return std::nullopt;
}

double millimetres_per_3mf_unit(const std::filesystem::path& path) {
  const std::string where = path.string();
  int code = 0;
  Archive archive(zip_open(where.c_str(), ZIP_RDONLY, &code), &zip_discard);
  if (!archive) throw geom::InputError(where, "cannot open the 3MF package (zip error " + std::to_string(code) + ")");
  const std::string part = model_part_name(archive.get());
  const auto model = read_entry(archive.get(), part, [](const std::string& t) { return !root_tag(t).empty(); });
  if (!model) throw geom::InputError(where, "the 3MF package has no readable model part '" + part + "'");
  const std::string_view tag = root_tag(*model);
  if (local_name(tag) != "model") throw geom::InputError(where, "the 3MF model part does not start with <model>");
  const auto unit = attribute(tag, "unit");
  if (!unit) return 1.0;  // the specification's default
  const auto mm = millimetres_per_3mf_unit(*unit);
  if (!mm) throw geom::InputError(where, "unknown 3MF unit '" + std::string(*unit) + "'");
  return *mm;
}

}  // namespace screwmesh::io

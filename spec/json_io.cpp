#include "screwmesh/spec/json_io.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "screwmesh/spec/json_stop.h"
#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::spec {

using core::InputError;
using geom::Vec3;

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index_path(const std::string& path, std::size_t i) {
  return core::element(path, i);
}

namespace {
// Arguments the library names otherwise than the contract's JSON keys: the relative screws of
// synthesize_rr, and the matrix of RigidTransform::from_matrix_checked (the value itself).
constexpr std::pair<std::string_view, std::string_view> kLibraryNames[] = {
    {"s12", "relative_screws[0]"}, {"s13", "relative_screws[1]"}, {"m", ""}};

// field with its first component (up to '.' or '[') put in the contract's words.
std::string contract_name(const std::string& field) {
  const std::size_t end = std::min(field.find('.'), field.find('['));
  const std::string_view head = std::string_view(field).substr(0, end);
  for (const auto& [library, contract] : kLibraryNames)
    if (head == library) {
      std::string rest = end == std::string::npos ? "" : field.substr(end);
      if (contract.empty() && !rest.empty() && rest[0] == '.') rest.erase(0, 1);
      return std::string(contract) + rest;
    }
  return field;
}
}  // namespace

InputError rerooted(const InputError& e, const std::string& parent, const std::string& unnamed) {
  const std::string field = contract_name(e.field_path.empty() ? unnamed : e.field_path);
  if (field.empty()) return InputError(parent, e.reason);
  return InputError(field[0] == '[' ? parent + field : child_path(parent, field), e.reason);
}

json parse_json(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source, "malformed JSON at byte " + std::to_string(e.byte));
  } catch (const json::out_of_range&) {
    // The lexer refuses the number before a reader sees it: find its field by parsing again.
    const JsonStop at = json_stop(text);
    const std::string shown = at.token.size() <= 24 ? at.token : "a number of " + std::to_string(at.token.size()) + " characters";
    throw InputError(at.path.empty() ? source : at.path,
                     shown + " is out of range (every number must be at most 1e15 in magnitude)");
  }
}

namespace {
// "(4 MiB)": the limit as a person reads it.
const std::string kLimitText = std::to_string(kMaxJsonInputBytes) + " bytes (" + std::to_string(kMaxJsonInputBytes >> 20) + " MiB)";

// All of `in`, refused once it holds more than kMaxJsonInputBytes (a 200 MB spec took 3.5 GB to
// parse): a spec is a few kilobytes.
std::string bounded_text(std::istream& in, const std::string& source) {
  std::string text;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, std::size_t(in.gcount()));
    if (text.size() > kMaxJsonInputBytes)
      throw InputError(source, "holds more than " + kLimitText + ", the most a JSON input may hold");
  }
  return text;
}
}  // namespace

json read_json_input(const std::string& file) {
  if (file == "-") return parse_json(bounded_text(std::cin, "<stdin>"), "<stdin>");
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (std::filesystem::is_directory(status)) throw InputError(file, "is a folder, not a JSON file");
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && size > kMaxJsonInputBytes)
      throw InputError(file, "is " + std::to_string(size) + " bytes; a JSON input may be at most " + kLimitText);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open input file");
  return parse_json(bounded_text(in, file), file);
}

std::string dumped(const json& j, int indent) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(const std::string& word, std::span<const char* const> names) {
  std::string best;
  std::size_t best_d = 3;  // suggest only within two edits
  for (const char* n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) { best_d = d; best = n; }
  }
  return best;
}

InputError unknown_key(const std::string& path, const std::string& key, std::span<const char* const> allowed) {
  const std::string best = nearest_name(key, allowed);
  return InputError(child_path(path, key),
                    best.empty() ? "unknown key" : "unknown key (did you mean \"" + best + "\"?)");
}

void check_keys(const json& obj, const std::string& path, std::initializer_list<const char*> allowed) {
  check_keys(obj, path, std::span<const char* const>(allowed.begin(), allowed.size()));
}

void check_keys(const json& obj, const std::string& path, std::span<const char* const> allowed) {
  if (!obj.is_object()) throw InputError(path.empty() ? "input" : path, "expected a JSON object");
  for (const auto& item : obj.items()) {
    const std::string& key = item.key();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
      throw unknown_key(path, key, allowed);
  }
}

const json& require(const json& obj, const std::string& path, const char* key) {
  if (!obj.is_object()) throw InputError(path.empty() ? "input" : path, "expected a JSON object");
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(child_path(path, key), "missing");
  return *it;
}

double read_number(const json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(path, "expected a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) throw InputError(path, "not a finite number");
  // Beyond this a value leaves the others of its spec no digit (doubles hold 16), and squares
  // and products of a few of them, which every formula takes, would overflow to infinity.
  if (std::abs(x) > kMaxMagnitude) {
    char text[96];
    std::snprintf(text, sizeof text, "%.3g is out of range (every number must be at most 1e15 in magnitude)", x);
    throw InputError(path, text);
  }
  return x;
}

Vec3 read_vec3(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) throw InputError(path, "expected [x, y, z]");
  return {read_number(j[0], index_path(path, 0)), read_number(j[1], index_path(path, 1)),
          read_number(j[2], index_path(path, 2))};
}

Vec3 read_unit_vec3(const json& j, const std::string& path) {
  const Vec3 v = read_vec3(j, path);
  const double n = v.norm();
  if (n == 0.0) throw InputError(path, "zero vector where a unit direction is needed");
  if (std::abs(n - 1.0) > kUnitTolerance) {
    std::ostringstream msg;
    msg << "direction is not unit (|v| = " << n << ")";
    throw InputError(path, msg.str());
  }
  return v / n;
}

geom::RigidTransform read_transform(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 4) throw InputError(path, "expected a 4×4 row-major array");
  geom::Mat4 m;
  for (std::size_t r = 0; r < 4; ++r) {
    const std::string rp = index_path(path, r);
    if (!j[r].is_array() || j[r].size() != 4) throw InputError(rp, "expected a row of 4 numbers");
    for (std::size_t c = 0; c < 4; ++c) m(r, c) = read_number(j[r][c], index_path(rp, c));
  }
  try {
    return geom::RigidTransform::from_matrix_checked(m, kUnitTolerance);
  } catch (const InputError& e) {
    throw rerooted(e, path, "");
  }
}

geom::Line read_line(const json& j, const std::string& path) {
  check_keys(j, path, {"direction", "moment"});
  const Vec3 d = read_unit_vec3(require(j, path, "direction"), child_path(path, "direction"));
  const Vec3 m = read_vec3(require(j, path, "moment"), child_path(path, "moment"));
  if (std::abs(d.dot(m)) > kUnitTolerance * std::max(1.0, m.norm()))
    throw InputError(child_path(path, "moment"), "moment is not orthogonal to direction");
  return geom::Line::from_plucker(d, m);
}

geom::Screw read_screw(const json& j, const std::string& path) {
  check_keys(j, path, {"direction", "point", "pitch"});
  const Vec3 d = read_unit_vec3(require(j, path, "direction"), child_path(path, "direction"));
  const Vec3 p = read_vec3(require(j, path, "point"), child_path(path, "point"));
  return geom::Screw::from_point_direction(p, d, read_number(require(j, path, "pitch"), child_path(path, "pitch")));
}

geom::FiniteScrew read_displacement(const json& j, const std::string& path) {
  check_keys(j, path, {"direction", "point", "angle_deg", "translation"});
  const Vec3 d = read_unit_vec3(require(j, path, "direction"), child_path(path, "direction"));
  const Vec3 p = read_vec3(require(j, path, "point"), child_path(path, "point"));
  const double a = read_number(require(j, path, "angle_deg"), child_path(path, "angle_deg"));
  const double t = read_number(require(j, path, "translation"), child_path(path, "translation"));
  return geom::FiniteScrew::from_axis(geom::Line::from_point_direction(p, d), a * core::kRadiansPerDegree, t);
}

json to_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json to_json(const geom::RigidTransform& t) {
  const geom::Mat4 m = t.matrix();
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2), m(r, 3)}));
  return rows;
}

json to_json(const geom::Line& l) {
  return {{"direction", to_json(l.direction)}, {"moment", to_json(l.moment)}};
}

json to_json(const geom::Screw& s) {
  return {{"direction", to_json(s.axis.direction)}, {"point", to_json(s.axis.point())}, {"pitch", s.pitch}};
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json displacement_json(const geom::FiniteScrew& s) {
  using geom::ScrewKind;
  json out;
  const bool located = s.kind == ScrewKind::screw;
  out["kind"] = s.kind == ScrewKind::screw ? "screw"
                : s.kind == ScrewKind::translation ? "translation" : "identity";
  out["direction"] = s.kind == ScrewKind::identity ? json(nullptr) : to_json(s.axis);
  out["point"] = located ? to_json(s.point) : json(nullptr);
  out["angle_deg"] = s.angle * core::kDegreesPerRadian;
  out["translation"] = s.translation;
  out["pitch"] = number_or_null(s.pitch());
  out["parkin_pitch"] = number_or_null(s.parkin_pitch());
  if (s.kind == ScrewKind::identity) out["note"] = "identity displacement: no screw axis";
  if (s.kind == ScrewKind::translation) out["note"] = "pure translation: infinite pitch, axis has no location";
  return out;
}

}  // namespace screwmesh::spec

#pragma once
// Reading the contract's JSON shapes (docs/cli.md) with errors that name the JSON path,
// and writing them back at full double precision.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "screwmesh/geom/finite_screw.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/screw.h"

namespace screwmesh::spec {

using nlohmann::json;

// Tolerance on |v| − 1 for vectors that must be unit, and on |RᵀR − I| for rotations.
inline constexpr double kUnitTolerance = 1e-5;

// "a.b", "a[2]": JSON paths for messages.
std::string child_path(const std::string& path, const std::string& key);
std::string index_path(const std::string& path, std::size_t i);

// e re-rooted under `parent`, for an error thrown by code that reads a sub-object: its field
// ("mu") becomes child_path(parent, field) ("combine.mu"); one that names no field gets
// child_path(parent, unnamed). The one place where the library's argument names become JSON
// paths: arguments named otherwise than the contract's keys ("s13" of synthesize_rr) are renamed
// ("relative_screws[1]"). The reason is kept.
core::InputError rerooted(const core::InputError& e, const std::string& parent, const std::string& unnamed);

// Parses text as JSON; a syntax error names source and byte offset, a number beyond a double's
// range its JSON path.
json parse_json(const std::string& text, const std::string& source);
// The most bytes a JSON input may hold: parsing takes about 17 bytes of memory a byte of text.
inline constexpr std::uintmax_t kMaxJsonInputBytes = std::uintmax_t(4) << 20;
// Reads FILE ("-" for standard input) and parses it; a folder, or more than kMaxJsonInputBytes,
// is refused before anything is parsed.
json read_json_input(const std::string& file);

// Refuses any key of obj not in allowed, with a did-you-mean when one is close.
void check_keys(const json& obj, const std::string& path, std::initializer_list<const char*> allowed);
void check_keys(const json& obj, const std::string& path, std::span<const char* const> allowed);
// The refusal of `key` of the object at path, not one of `allowed`: "unknown key", with the
// did-you-mean of nearest_name when there is one. check_keys throws it.
core::InputError unknown_key(const std::string& path, const std::string& key, std::span<const char* const> allowed);
// obj[key], refusing a missing key.
const json& require(const json& obj, const std::string& path, const char* key);

// j as text (indent as json::dump), with bytes that are not UTF-8 (a path's, say) replaced by
// U+FFFD rather than thrown on: the output of a command is always valid JSON.
std::string dumped(const json& j, int indent = 2);
// How far apart two words are (Levenshtein), for the did-you-means.
std::size_t edit_distance(const std::string& a, const std::string& b);
// The name of `names` nearest to `word` within two edits (the first of the nearest), or "" when
// none is that near: what a did-you-mean suggests.
std::string nearest_name(const std::string& word, std::span<const char* const> names);

// The largest magnitude a spec's number may have.
constexpr double kMaxMagnitude = 1e15;
// A finite JSON number of magnitude at most kMaxMagnitude; InputError(path) otherwise.
double read_number(const json& j, const std::string& path);
geom::Vec3 read_vec3(const json& j, const std::string& path);
// A vec3 that must be unit within kUnitTolerance (zero and non-unit refused); returned normalized.
geom::Vec3 read_unit_vec3(const json& j, const std::string& path);
geom::RigidTransform read_transform(const json& j, const std::string& path);
geom::Line read_line(const json& j, const std::string& path);
// A `screw` (direction, point, pitch); point may be any point of the axis.
geom::Screw read_screw(const json& j, const std::string& path);
// A `displacement` (direction, point, angle_deg, translation) as a finite screw.
geom::FiniteScrew read_displacement(const json& j, const std::string& path);

json to_json(const geom::Vec3& v);
json to_json(const geom::RigidTransform& t);
json to_json(const geom::Line& l);
// The contract's `screw`: direction, point (the foot from the origin), pitch.
json to_json(const geom::Screw& s);
// A number, or null when it is not finite (e.g. the pitch of a pure translation).
json number_or_null(double x);
// The contract's `displacement` plus "pitch", "parkin_pitch" and "kind".
json displacement_json(const geom::FiniteScrew& s);

}  // namespace screwmesh::spec

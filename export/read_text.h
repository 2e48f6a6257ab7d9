#pragma once
// Private to screwmesh_export: the words and numbers of the text mesh formats (ASCII STL and PLY,
// OBJ, MTL, 3MF attributes), read without locale and without trusting them.
#include <cstdint>
#include <optional>
#include <string_view>

namespace screwmesh::export_ {

// The next word of text at `at` (spaces, tabs, CR and, when `cross_lines`, LF skipped first),
// `at` moved past it; empty at the end of the text (or of the line).
std::string_view next_word(std::string_view text, std::size_t& at, bool cross_lines = true);

// The line of text that starts at `at` (without its LF and trailing CR), `at` moved past the LF.
std::string_view next_line(std::string_view text, std::size_t& at);

// A decimal number (optionally signed, with exponent; no "nan"/"inf"), rounded to float as every
// mesh format stores it; nullopt when word is not a finite number or overflows a float.
std::optional<double> parse_float_number(std::string_view word);

// A decimal integer (optionally signed) in int64 range; nullopt otherwise.
std::optional<std::int64_t> parse_integer(std::string_view word);

}  // namespace screwmesh::export_

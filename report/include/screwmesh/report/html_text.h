#pragma once
// Text for report.html: escaping, and JSON values printed exactly as report.json prints them.
#include <string>

#include "screwmesh/spec/json_io.h"

namespace screwmesh::report {

using nlohmann::json;

// text with &, <, >, " and ' escaped, safe inside an element or a quoted attribute.
std::string html_escape(const std::string& text);

// A JSON value as report.json spells it, on one line: a number by nlohmann's shortest round-trip
// form (the same digits as report.json), an array as "[x, y, z]" (JSON), a string alone unquoted.
// So the page's numbers are report.json's numbers, not a rounding of them.
std::string value_text(const json& v);
// v as the page shows it to a person: each float to ten significant digits, or in scientific
// notation with two (a residual); strings and integers as value_text.
std::string shown_text(const json& v, bool scientific);

// A relative file path as a URL path (href, src): every byte but letters, digits, "-._~/"
// percent-encoded, so a part named "a b#1" still links to its file.
std::string url_path(const std::string& path);

}  // namespace screwmesh::report

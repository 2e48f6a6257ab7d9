#pragma once
// Where the JSON parser stops on a text it refuses: the JSON path of the value it was reading,
// so that a refusal the parser makes itself (a number beyond a double's range, which nlohmann
// refuses while lexing, before any reader sees the value) names its field as read_number would.
#include <string>

namespace screwmesh::spec {

struct JsonStop {
  std::string path;   // "task.relative_screws[0].translation", "transform[0][3]"; "" at the root
  std::string token;  // the text of the token refused there, as written ("1e400")
};

// Parses text again, tracking the path of every value, and returns where the parser stopped
// (the end of the text, path "", when it parses).
JsonStop json_stop(const std::string& text);

}  // namespace screwmesh::spec

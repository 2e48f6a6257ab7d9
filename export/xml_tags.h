#pragma once
// Private to screwmesh_export: the tags of an XML text one at a time (the 3MF package's
// relationships and model), without a DOM: the model may be hundreds of megabytes.
#include <optional>
#include <string>
#include <string_view>

namespace screwmesh::export_ {

// One markup item: a start, end or empty-element tag; comments, processing instructions,
// declarations and CDATA are skipped by next_tag.
struct XmlTag {
  std::string_view text;  // from '<' to '>'
  std::string_view name;  // local name, namespace prefix dropped
  bool is_end = false;    // </name>
  bool is_empty = false;  // <name ... />
};

// The next tag at or after `at`, `at` moved past it; nullopt at the end of the text or when a tag
// is cut off (*cut_off set then).
std::optional<XmlTag> next_tag(std::string_view text, std::size_t& at, bool* cut_off = nullptr);

// The raw value of attribute `name` in a tag (no entity decoding), nullopt when absent.
std::optional<std::string_view> xml_attribute(std::string_view tag, std::string_view name);

// value with the predefined entities (&amp; &lt; &gt; &quot; &apos;) and character references
// (&#N; &#xN;) replaced; others left as written.
std::string xml_decoded(std::string_view value);

}  // namespace screwmesh::export_

#pragma once
// Private to screwmesh_export: UUIDs derived from content, so that one spec gives one file (3MF
// objects, build items and the build carry UUIDs, which lib3mf would draw at random).
#include <string>
#include <string_view>

namespace screwmesh::export_ {

// A UUID (RFC 9562 version 8, "custom": no registered hash is claimed) whose 122 free bits are a
// 128-bit hash of `content`, as lowercase "xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx". The same content
// gives the same UUID on every machine; different content a different one but for hash collisions.
std::string content_uuid(std::string_view content);

}  // namespace screwmesh::export_

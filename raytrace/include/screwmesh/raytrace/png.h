#pragma once
// PNG files through libpng: 8-bit RGB, or RGBA when the image has alpha.
#include <filesystem>

#include "screwmesh/raytrace/image.h"

namespace screwmesh::raytrace {

// Writes `image` to `path` atomically: a temporary name in the same folder, then rename, so that
// a failure leaves no partial file. Throws core::OutputError naming the path on failure.
void write_png(const Image& image, const std::filesystem::path& path);

// Reads an 8-bit RGB or RGBA PNG (other formats converted by libpng); has_alpha tells which.
// Throws core::InputError naming the path when it is no readable PNG.
Image read_png(const std::filesystem::path& path);

}  // namespace screwmesh::raytrace

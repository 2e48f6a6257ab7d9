// PNG reading and writing with libpng's simplified API.
#include "screwmesh/raytrace/png.h"

#include <png.h>

#include <cstring>
#include <string>
#include <system_error>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/core/error.h"

namespace screwmesh::raytrace {

void write_png(const Image& image, const std::filesystem::path& path) {
  core::AtomicOutput out;  // a short write (disk full, size limit) leaves no temporary
  const std::filesystem::path tmp = out.temporary_for(path);
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGBA;
  const bool ok = image.width > 0 && image.height > 0 &&
                  image.rgba.size() == std::size_t(image.width) * std::size_t(image.height) * 4;
  if (!ok) throw core::OutputError(path.string() + ": image has no pixels");
  if (image.has_alpha) {
    if (!png_image_write_to_file(&png, tmp.c_str(), 0, image.rgba.data(), 0, nullptr))
      throw core::OutputError(path.string() + ": cannot write PNG: " + png.message);
  } else {
    // Opaque: store RGB, a quarter smaller.
    std::vector<std::uint8_t> rgb(std::size_t(image.width) * std::size_t(image.height) * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
      std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, tmp.c_str(), 0, rgb.data(), 0, nullptr))
      throw core::OutputError(path.string() + ": cannot write PNG: " + png.message);
  }
  out.commit();
}

Image read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw core::InputError(path.string(), std::string("cannot read PNG: ") + png.message);
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = PNG_FORMAT_RGBA;
  Image image(int(png.width), int(png.height), alpha);
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr))
    throw core::InputError(path.string(), std::string("cannot read PNG: ") + png.message);
  return image;
}

}  // namespace screwmesh::raytrace

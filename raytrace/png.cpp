// PNG reading and writing with libpng's simplified API.
#include "screwmesh/raytrace/png.h"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace screwmesh::raytrace {

void write_png(const Image& image, const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  std::string name = path.filename().string();
  name.insert(0, 1, '.');
  name += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const fs::path tmp = path.parent_path() / name;
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGBA;
  const bool ok = image.width > 0 && image.height > 0 &&
                  image.rgba.size() == std::size_t(image.width) * std::size_t(image.height) * 4;
  if (!ok) throw std::runtime_error(path.string() + ": image has no pixels");
  if (image.has_alpha) {
    if (!png_image_write_to_file(&png, tmp.c_str(), 0, image.rgba.data(), 0, nullptr)) {
      std::error_code ignored;
      fs::remove(tmp, ignored);  // a short write (disk full, size limit) leaves no temporary
      throw std::runtime_error(path.string() + ": cannot write PNG: " + png.message);
    }
  } else {
    // Opaque: store RGB, a quarter smaller.
    std::vector<std::uint8_t> rgb(std::size_t(image.width) * std::size_t(image.height) * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
      std::memcpy(&rgb[3 * i], &image.rgba[4 * i], 3);
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, tmp.c_str(), 0, rgb.data(), 0, nullptr)) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error(path.string() + ": cannot write PNG: " + png.message);
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp);
    throw std::runtime_error(path.string() + ": cannot write PNG: " + ec.message());
  }
}

Image read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error(path.string() + ": cannot read PNG: " + png.message);
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = PNG_FORMAT_RGBA;
  Image image(int(png.width), int(png.height), alpha);
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr))
    throw std::runtime_error(path.string() + ": cannot read PNG: " + png.message);
  return image;
}

}  // namespace screwmesh::raytrace

#include "host/view/png.hpp"

#include <png.h>

#include <cstring>

namespace host {
namespace view {

static_assert(sizeof(Colour) == 3, "Image pixels are packed RGB");

bool write_png(const std::string& path, const Image& image, std::string& error) {
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  p.width = static_cast<png_uint_32>(image.width);
  p.height = static_cast<png_uint_32>(image.height);
  p.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&p, path.c_str(), 0, image.pixels.data(), 0, nullptr)) {
    error = path + ": " + p.message;
    return false;
  }
  return true;
}

bool read_png(const std::string& path, Image& image, std::string& error) {
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, path.c_str())) {
    error = path + ": " + p.message;
    return false;
  }
  p.format = PNG_FORMAT_RGB;
  image = Image(static_cast<int>(p.width), static_cast<int>(p.height), Colour{});
  if (!png_image_finish_read(&p, nullptr, image.pixels.data(), 0, nullptr)) {
    error = path + ": " + p.message;
    png_image_free(&p);
    return false;
  }
  return true;
}

}  // namespace view
}  // namespace host

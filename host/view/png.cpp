#include "host/view/png.hpp"

#include <cstring>

#include "host/image/rgb_image.hpp"

namespace host {
namespace view {

static_assert(sizeof(Colour) == 3, "Image pixels are packed RGB");

bool write_png(const std::string& path, const Image& image, std::string& error) {
  image::RgbImage rgb;
  rgb.width = image.width;
  rgb.height = image.height;
  rgb.rgb.resize(3 * image.pixels.size());
  if (!image.pixels.empty()) std::memcpy(rgb.rgb.data(), image.pixels.data(), rgb.rgb.size());
  try {
    image::write_png(path, rgb);
  } catch (const image::ImageError& e) {
    error = e.what();
    return false;
  }
  return true;
}

bool read_png(const std::string& path, Image& image, std::string& error) {
  try {
    const image::RgbImage rgb = image::read_png(path);
    image = Image(rgb.width, rgb.height, Colour{});
    std::memcpy(image.pixels.data(), rgb.rgb.data(), rgb.rgb.size());
  } catch (const image::ImageError& e) {
    error = e.what();
    return false;
  }
  return true;
}

}  // namespace view
}  // namespace host

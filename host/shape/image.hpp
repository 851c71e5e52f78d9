// Images for the shape-based vision (thesis chapter 11): the host's RGB
// image and its files (host/image/rgb_image.hpp), and the luma plane the
// gradients run on.
#pragma once
#include <cstdint>
#include <vector>
#include "host/image/rgb_image.hpp"

namespace host {
namespace shape {

using image::ImageError;
using image::kMaxImageSide;
using image::read_image;
using image::read_png;
using image::read_ppm;
using image::RgbImage;
using image::write_png;

// One byte a pixel, row-major.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<uint8_t> value;
  uint8_t at(int x, int y) const { return value[static_cast<size_t>(y) * width + x]; }
};

// ITU-R BT.601 luma, full range, integer: (77 R + 150 G + 29 B) / 256. The
// robot's camera gives Y directly; a PC file gets it here.
GreyImage luma_of(const RgbImage& image);

}  // namespace shape
}  // namespace host

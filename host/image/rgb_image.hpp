// The host's one image type and its files: 8-bit RGB in memory, read from
// binary PPM (P6) or PNG (by content), written as PNG. Used by the
// shape-based vision (host/shape), the vision module's image files
// (host/vision/image_file) and the viewer (host/view/png). Errors throw
// ImageError naming the file and what is wrong; nothing here aborts on a
// bad file, and a header's size is checked before anything is allocated.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace host {
namespace image {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes a pixel
  const uint8_t* pixel(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
  uint8_t* pixel(int x, int y) { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// The largest side read: 8192 pixels (an 8k x 8k RGB is 192 MB; robot
// cameras are far smaller).
constexpr int kMaxImageSide = 8192;

RgbImage read_ppm(const std::string& path);
RgbImage read_png(const std::string& path);  // 8-bit grey, grey+alpha, RGB, RGBA, palette; alpha dropped
// By content: "P6" is PPM, the PNG signature is PNG, anything else an ImageError.
RgbImage read_image(const std::string& path);
void write_png(const std::string& path, const RgbImage& image);

}  // namespace image
}  // namespace host

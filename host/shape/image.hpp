// Images for the shape-based vision (thesis chapter 11): 8-bit RGB in
// memory, read from binary PPM (P6) or PNG, written as PNG, and the luma
// plane the gradients run on. Errors throw ImageError naming the file and
// what is wrong; nothing here aborts on a bad file.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace host {
namespace shape {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes a pixel
  const uint8_t* pixel(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
  uint8_t* pixel(int x, int y) { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// One byte a pixel, row-major.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<uint8_t> value;
  uint8_t at(int x, int y) const { return value[static_cast<size_t>(y) * width + x]; }
};

// The largest side read: 8192 pixels (an 8k x 8k RGB is 192 MB; robot
// cameras are far smaller).
constexpr int kMaxImageSide = 8192;

RgbImage read_ppm(const std::string& path);
RgbImage read_png(const std::string& path);  // 8-bit grey, grey+alpha, RGB, RGBA, palette; alpha dropped
// By content: "P6" is PPM, the PNG signature is PNG, anything else an ImageError.
RgbImage read_image(const std::string& path);
void write_png(const std::string& path, const RgbImage& image);

// ITU-R BT.601 luma, full range, integer: (77 R + 150 G + 29 B) / 256. The
// robot's camera gives Y directly; a PC file gets it here.
GreyImage luma_of(const RgbImage& image);

}  // namespace shape
}  // namespace host

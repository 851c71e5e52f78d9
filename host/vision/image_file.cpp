#include "host/vision/image_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace host {
namespace vision {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open(const std::string& path, const char* mode) {
  File f(std::fopen(path.c_str(), mode));
  if (!f) throw ImageError(path + ": cannot open (" + std::strerror(errno) + ")");
  return f;
}

}  // namespace

RgbImage fit_to_camera(const RgbImage& image, const std::string& path) {
  int factor = image.width == 160 && image.height == 120   ? 1
               : image.width == 320 && image.height == 240 ? 2
               : image.width == 640 && image.height == 480 ? 4
                                                           : 0;
  if (factor == 0)
    throw ImageError(path + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     "; the camera's images are 160x120 (320x240 and 640x480 are scaled down)");
  RgbImage out;
  out.width = 160, out.height = 120;
  out.rgb.resize(160 * 120 * 3);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx) sum += image.pixel(x * factor + dx, y * factor + dy)[c];
        out.rgb[3 * (static_cast<size_t>(y) * 160 + x) + c] =
            static_cast<uint8_t>((sum + factor * factor / 2) / (factor * factor));
      }
  return out;
}

void ycrcb_of_rgb(const uint8_t* rgb, uint8_t& y, uint8_t& cr, uint8_t& cb) {
  auto clamp = [](double v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v + 0.5); };
  double r = rgb[0], g = rgb[1], b = rgb[2];
  y = clamp(16 + (65.481 * r + 128.553 * g + 24.966 * b) / 255);
  cb = clamp(128 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255);
  cr = clamp(128 + (112.0 * r - 93.786 * g - 18.214 * b) / 255);
}

std::vector<uint8_t> stream_of_image(const RgbImage& image) {
  std::vector<uint8_t> stream(static_cast<size_t>(image.height) * image.width * 2);
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u + 1 < image.width; u += 2) {
      uint8_t y0, cr0, cb0, y1, cr1, cb1;
      ycrcb_of_rgb(image.pixel(u, v), y0, cr0, cb0);
      ycrcb_of_rgb(image.pixel(u + 1, v), y1, cr1, cb1);
      uint8_t* out = &stream[static_cast<size_t>(2) * image.width * v + 2 * u];
      out[0] = static_cast<uint8_t>(((cb0 + cb1 + 1) / 2) >> 4);
      out[1] = static_cast<uint8_t>(y0 >> 4);
      out[2] = static_cast<uint8_t>(((cr0 + cr1 + 1) / 2) >> 4);
      out[3] = static_cast<uint8_t>(y1 >> 4);
    }
  return stream;
}

vision_fw::Lut read_lut(const std::string& path) {
  File f = open(path, "rb");
  vision_fw::Lut lut;
  size_t n = std::fread(lut.entry, 1, sizeof lut.entry, f.get());
  if (n != sizeof lut.entry || std::fgetc(f.get()) != EOF)
    throw ImageError(path + ": a LUT file is exactly 4096 bytes (one class a 12-bit colour code)");
  return lut;
}

void write_lut(const std::string& path, const vision_fw::Lut& lut) {
  File f = open(path, "wb");
  if (std::fwrite(lut.entry, 1, sizeof lut.entry, f.get()) != sizeof lut.entry || std::fflush(f.get()) != 0)
    throw ImageError(path + ": cannot write the LUT");
}

}  // namespace vision
}  // namespace host

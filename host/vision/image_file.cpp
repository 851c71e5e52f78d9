#include "host/vision/image_file.hpp"

#include <png.h>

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

// A PPM header number: skips whitespace and # comments.
long header_number(std::FILE* f, const std::string& path, const char* what) {
  int c = std::fgetc(f);
  for (;;) {
    while (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = std::fgetc(f);
    if (c != '#') break;
    while (c != '\n' && c != EOF) c = std::fgetc(f);
  }
  long n = -1;
  while (c >= '0' && c <= '9') {
    n = (n < 0 ? 0 : n * 10) + (c - '0');
    if (n > 100000) throw ImageError(path + ": PPM " + what + " too large");
    c = std::fgetc(f);
  }
  if (n < 0) throw ImageError(path + ": PPM header: no " + what);
  return n;
}

RgbImage read_ppm(std::FILE* f, const std::string& path) {
  RgbImage image;
  image.width = static_cast<int>(header_number(f, path, "width"));
  image.height = static_cast<int>(header_number(f, path, "height"));
  long maxval = header_number(f, path, "maxval");
  if (image.width == 0 || image.height == 0) throw ImageError(path + ": PPM of no pixels");
  if (maxval != 255) throw ImageError(path + ": PPM maxval " + std::to_string(maxval) + ", only 255 is read");
  image.rgb.resize(static_cast<size_t>(image.width) * image.height * 3);
  if (std::fread(image.rgb.data(), 1, image.rgb.size(), f) != image.rgb.size())
    throw ImageError(path + ": PPM ends before its " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " pixels");
  return image;
}

// libpng's errors: the message kept for the ImageError, no print.
struct PngMessage {
  char text[128] = "";
};
void png_error_quiet(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessage*>(png_get_error_ptr(png));
  std::snprintf(m->text, sizeof m->text, "%s", message);
  png_longjmp(png, 1);
}
void png_warning_quiet(png_structp, png_const_charp) {}

RgbImage read_png(std::FILE* f, const std::string& path) {
  PngMessage message;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, png_error_quiet, png_warning_quiet);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ImageError(path + ": out of memory for libpng");
  }
  RgbImage image;
  std::vector<png_bytep> rows;
  // libpng reports errors by longjmp: nothing with a destructor is made
  // between here and the end of the decode.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ImageError(path + ": not a readable PNG (" + message.text + ")");
  }
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != static_cast<size_t>(image.width) * 3) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ImageError(path + ": PNG not convertible to 8-bit RGB");
  }
  image.rgb.resize(static_cast<size_t>(image.width) * image.height * 3);
  rows.resize(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = &image.rgb[static_cast<size_t>(y) * image.width * 3];
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace

RgbImage read_image(const std::string& path) {
  File f = open(path, "rb");
  unsigned char magic[8] = {};
  size_t n = std::fread(magic, 1, sizeof magic, f.get());
  if (n >= 2 && magic[0] == 'P' && magic[1] == '6') {
    std::fseek(f.get(), 2, SEEK_SET);
    return read_ppm(f.get(), path);
  }
  if (n == 8 && png_sig_cmp(magic, 0, 8) == 0) {
    std::fseek(f.get(), 0, SEEK_SET);
    return read_png(f.get(), path);
  }
  throw ImageError(path + ": neither a binary PPM (P6) nor a PNG");
}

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

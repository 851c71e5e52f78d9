#include "host/shape/image.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace host {
namespace shape {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_or_throw(const std::string& path, const char* mode) {
  File f(std::fopen(path.c_str(), mode));
  if (!f) throw ImageError(path + ": cannot open (" + std::strerror(errno) + ")");
  return f;
}

// A PPM header number: skips whitespace and # comments, then one whitespace byte must follow.
int ppm_number(std::FILE* f, const std::string& path, const char* what) {
  int c = std::fgetc(f);
  for (;;) {
    while (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = std::fgetc(f);
    if (c != '#') break;
    while (c != '\n' && c != EOF) c = std::fgetc(f);
  }
  if (c < '0' || c > '9') throw ImageError(path + ": bad PPM header: expected the " + what);
  long value = 0;
  while (c >= '0' && c <= '9') {
    value = value * 10 + (c - '0');
    if (value > kMaxImageSide) throw ImageError(path + ": bad PPM header: " + what + " over " + std::to_string(kMaxImageSide));
    c = std::fgetc(f);
  }
  if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
    throw ImageError(path + ": bad PPM header: no whitespace after the " + what);
  return static_cast<int>(value);
}

void check_size(const std::string& path, long width, long height) {
  if (width <= 0 || height <= 0) throw ImageError(path + ": empty image");
  if (width > kMaxImageSide || height > kMaxImageSide)
    throw ImageError(path + ": " + std::to_string(width) + "x" + std::to_string(height) + " is larger than " +
                     std::to_string(kMaxImageSide) + " a side");
}

// libpng reports errors through longjmp; its message is kept for the exception.
struct PngErrors {
  std::jmp_buf jump;
  char message[200] = "";
};
void png_error_fn(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  std::longjmp(errors->jump, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

}  // namespace

RgbImage read_ppm(const std::string& path) {
  File f = open_or_throw(path, "rb");
  char magic[2] = {0, 0};
  if (std::fread(magic, 1, 2, f.get()) != 2 || magic[0] != 'P' || magic[1] != '6')
    throw ImageError(path + ": not a binary PPM (P6) file");
  RgbImage image;
  image.width = ppm_number(f.get(), path, "width");
  image.height = ppm_number(f.get(), path, "height");
  int maxval = ppm_number(f.get(), path, "maxval");
  check_size(path, image.width, image.height);
  if (maxval != 255) throw ImageError(path + ": PPM maxval " + std::to_string(maxval) + ", only 255 is supported");
  // What the header promises must be in the file before it is allocated.
  const size_t need = 3 * static_cast<size_t>(image.width) * image.height;
  const long here = std::ftell(f.get());
  if (here >= 0 && std::fseek(f.get(), 0, SEEK_END) == 0) {
    const long end = std::ftell(f.get());
    if (end - here < static_cast<long>(need))
      throw ImageError(path + ": truncated PPM: " + std::to_string(end - here) + " of " + std::to_string(need) +
                       " pixel bytes");
    std::fseek(f.get(), here, SEEK_SET);
  }
  image.rgb.resize(need);
  size_t got = std::fread(image.rgb.data(), 1, image.rgb.size(), f.get());
  if (got != image.rgb.size())
    throw ImageError(path + ": truncated PPM: " + std::to_string(got) + " of " + std::to_string(image.rgb.size()) +
                     " pixel bytes");
  return image;
}

RgbImage read_png(const std::string& path) {
  File f = open_or_throw(path, "rb");
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw ImageError(path + ": not a PNG file");
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, png_error_fn, png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ImageError(path + ": out of memory for the PNG decoder");
  }
  RgbImage image;
  std::vector<png_bytep> rows;
  // Nothing with a destructor is created between setjmp and the decoding below.
  if (setjmp(errors.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ImageError(path + ": bad PNG: " + errors.message);
  }
  png_init_io(png, f.get());
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_read_info(png, info);
  png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_set_interlace_handling(png);  // Adam7 files decode whole by png_read_image
  png_read_update_info(png, info);
  if (png_get_channels(png, info) != 3 || png_get_bit_depth(png, info) != 8) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ImageError(path + ": PNG colour type not supported");
  }
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.rgb.resize(3 * static_cast<size_t>(width) * height);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.pixel(0, static_cast<int>(y));
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

RgbImage read_image(const std::string& path) {
  unsigned char head[8] = {0};
  {
    File f = open_or_throw(path, "rb");
    size_t n = std::fread(head, 1, sizeof head, f.get());
    if (n >= 2 && head[0] == 'P' && head[1] == '6') return read_ppm(path);
    if (n == 8 && png_sig_cmp(head, 0, 8) == 0) return read_png(path);
  }
  throw ImageError(path + ": neither a binary PPM (P6) nor a PNG file");
}

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height)
    throw ImageError(path + ": nothing to write (empty or inconsistent image)");
  File f = open_or_throw(path, "wb");
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, png_error_fn, png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw ImageError(path + ": out of memory for the PNG encoder");
  }
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.pixel(0, y));
  if (setjmp(errors.jump)) {
    png_destroy_write_struct(&png, &info);
    throw ImageError(path + ": cannot write PNG: " + errors.message);
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0) throw ImageError(path + ": cannot write (" + std::strerror(errno) + ")");
}

GreyImage luma_of(const RgbImage& image) {
  GreyImage grey;
  grey.width = image.width;
  grey.height = image.height;
  grey.value.resize(static_cast<size_t>(image.width) * image.height);
  const uint8_t* p = image.rgb.data();
  for (size_t i = 0; i < grey.value.size(); ++i, p += 3)
    grey.value[i] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8);
  return grey;
}

}  // namespace shape
}  // namespace host

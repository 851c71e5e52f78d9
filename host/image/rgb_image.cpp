#include "host/image/rgb_image.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace host {
namespace image {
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

// libpng's simplified API: any PNG to 8-bit RGB,
// errors as messages, no longjmp through our frames; the size is checked
// between the header and the pixels.
RgbImage read_png(const std::string& path) {
  {
    File f = open_or_throw(path, "rb");
    unsigned char signature[8];
    if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
      throw ImageError(path + ": not a PNG file");
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) throw ImageError(path + ": bad PNG: " + png.message);
  try {
    check_size(path, png.width, png.height);
  } catch (...) {
    png_image_free(&png);
    throw;
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw ImageError(path + ": bad PNG: " + message);
  }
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
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr))
    throw ImageError(path + ": cannot write PNG: " + png.message);
}

}  // namespace image
}  // namespace host

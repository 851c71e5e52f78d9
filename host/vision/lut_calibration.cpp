#include "host/vision/lut_calibration.hpp"

#include <cstdlib>
#include <cstring>

namespace host {
namespace vision {
namespace {

constexpr int kWidth = 160, kHeight = 120;

// The code vision_fw looks up for pixel (u, v) of a stream (as
// world::CameraFrame::code_at): its Y, its pair's Cr and Cb.
uint16_t code_at(const std::vector<uint8_t>& stream, int u, int v) {
  const uint8_t* pair = &stream[static_cast<size_t>(2) * kWidth * v + 2 * (u & ~1)];
  return vision_fw::colour_code(pair[1 + 2 * (u & 1)], pair[2], pair[0]);
}

}  // namespace

vision_fw::Lut empty_lut() {
  vision_fw::Lut lut;
  std::memset(lut.entry, 0, sizeof lut.entry);
  return lut;
}

std::vector<uint8_t> mask_classes(const RgbImage& image, const RgbImage& mask, const std::string& what) {
  if (image.width != mask.width || image.height != mask.height)
    throw ImageError(what + ": the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                     ", the image " + std::to_string(image.width) + "x" + std::to_string(image.height));
  fit_to_camera(image, what);  // the size check
  int factor = image.width / kWidth;
  std::vector<uint8_t> classes(static_cast<size_t>(kWidth) * kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) classes[static_cast<size_t>(y) * kWidth + x] = mask.pixel(x * factor, y * factor)[0];
  return classes;
}

void LutBuilder::add_labels(const std::vector<uint8_t>& stream, const std::vector<uint8_t>& classes) {
  if (stream.size() != static_cast<size_t>(kWidth) * kHeight * 2 || classes.size() != static_cast<size_t>(kWidth) * kHeight)
    throw ImageError("LUT builder: a 160x120 image and 160x120 labels");
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      uint8_t object = classes[static_cast<size_t>(v) * kWidth + u];
      if (object == 0) continue;
      ++votes_[code_at(stream, u, v)][object];
      ++labelled_;
    }
}

void LutBuilder::add_mask(const RgbImage& image, const RgbImage& mask, const std::string& what) {
  std::vector<uint8_t> classes = mask_classes(image, mask, what);
  add_labels(stream_of_image(fit_to_camera(image, what)), classes);
}

void LutBuilder::add_colour(const uint8_t rgb[3], uint8_t object, int radius) {
  uint8_t y, cr, cb;
  ycrcb_of_rgb(rgb, y, cr, cb);
  picks_.push_back({y, cr, cb, object, radius});
}

vision_fw::Lut LutBuilder::build(const vision_fw::Lut& base, uint32_t min_votes, int grow_steps) const {
  vision_fw::Lut lut = base;
  // A code's nibble cell is [16 n, 16 n + 15]: it is picked when the cell
  // meets the box of +-radius around the colour.
  auto near = [](int value, int nibble, int radius) { return value + radius >= 16 * nibble && value - radius <= 16 * nibble + 15; };
  for (const Pick& p : picks_)
    for (int code = 0; code < vision_fw::kLutSize; ++code)
      if (near(p.y, code >> 8, p.radius) && near(p.cr, (code >> 4) & 15, p.radius) && near(p.cb, code & 15, p.radius))
        lut.entry[code] = p.object;
  std::vector<bool> voted(vision_fw::kLutSize, false);
  for (int code = 0; code < vision_fw::kLutSize; ++code) {
    uint32_t best = 0;
    int best_object = -1;
    for (int object = 1; object < 256; ++object)
      if (votes_[code][object] > best) best = votes_[code][object], best_object = object;
    if (best_object >= 0 && best >= min_votes) {
      lut.entry[code] = static_cast<uint8_t>(best_object);
      voted[code] = true;
    }
  }
  // Growing: a code nobody voted for takes the class its voted neighbours
  // (one nibble off in Y, Cr or Cb) agree on most, one step at a time.
  for (int step = 0; step < grow_steps; ++step) {
    std::vector<bool> next = voted;
    vision_fw::Lut grown = lut;
    for (int code = 0; code < vision_fw::kLutSize; ++code) {
      if (voted[code]) continue;
      int count[256] = {};
      int shifts[3] = {8, 4, 0};
      for (int s : shifts)
        for (int d : {-1, 1}) {
          int n = ((code >> s) & 15) + d;
          if (n < 0 || n > 15) continue;
          int neighbour = (code & ~(15 << s)) | (n << s);
          if (voted[neighbour]) ++count[lut.entry[neighbour]];
        }
      int best = 0;
      for (int object = 1; object < 256; ++object)
        if (count[object] > count[best]) best = object;
      if (count[best] > 0) {
        grown.entry[code] = static_cast<uint8_t>(best);
        next[code] = true;
      }
    }
    lut = grown;
    voted = next;
  }
  return lut;
}

double label_accuracy(const vision_fw::Lut& lut, const std::vector<uint8_t>& stream, const std::vector<uint8_t>& classes) {
  uint64_t labelled = 0, right = 0;
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      uint8_t object = classes[static_cast<size_t>(v) * kWidth + u];
      if (object == 0) continue;
      ++labelled;
      right += vision_fw::lut_class(lut.entry, code_at(stream, u, v)) == object;
    }
  return labelled ? static_cast<double>(right) / labelled : 0.0;
}

}  // namespace vision
}  // namespace host

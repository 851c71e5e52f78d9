// Host only: building vision_fw's colour LUT from labelled examples (issue
// 4 part 5). The thesis's module is calibrated by uploading a LUT (10.2);
// this makes one from
//   - class masks: an image and a mask of the same size whose pixels are
//     the class of the image's pixel (0 = not labelled): every labelled
//     pixel votes for its class at its 12-bit colour code as the camera's
//     port sees it (its Y nibble, its pixel pair's Cr and Cb nibbles);
//     a code takes the class with the most votes (at least min_votes);
//   - picked colours: an RGB colour and a radius in 8-bit YCrCb units: the
//     codes whose nibble cells lie within the box around it;
// and fills codes nobody voted for from their nearest voted neighbours
// (grow_steps of one nibble in Y, Cr or Cb), over a base table (empty or
// the built-in kDefaultLut).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "host/vision/image_file.hpp"
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace vision {

class LutBuilder {
 public:
  // Votes of a mask (its red channel; grey PNGs are grey in all three);
  // throws ImageError when the sizes differ.
  void add_mask(const RgbImage& image, const RgbImage& mask, const std::string& what);
  // Votes of an image and its classes, row-major (a rendered frame's truth).
  void add_labels(const std::vector<uint8_t>& stream, const std::vector<uint8_t>& classes);
  // Every code within `radius` (8-bit units) of the colour's Y, Cr and Cb.
  void add_colour(const uint8_t rgb[3], uint8_t object, int radius);
  // The table: picked colours over the base, then the votes, then growing.
  vision_fw::Lut build(const vision_fw::Lut& base, uint32_t min_votes = 1, int grow_steps = 0) const;
  uint64_t labelled_pixels() const { return labelled_; }

 private:
  std::vector<std::array<uint32_t, 256>> votes_ = std::vector<std::array<uint32_t, 256>>(vision_fw::kLutSize);
  struct Pick {
    uint8_t y, cr, cb, object;
    int radius;
  };
  std::vector<Pick> picks_;
  uint64_t labelled_ = 0;
};

// The share of labelled pixels (class != 0) the LUT gives their label.
double label_accuracy(const vision_fw::Lut& lut, const std::vector<uint8_t>& stream,
                      const std::vector<uint8_t>& classes);
// A mask's classes at the camera's 160x120, row-major: its red channel, one
// pixel of each block for a larger mask (classes are not averaged); throws
// ImageError when it and the image differ in size.
std::vector<uint8_t> mask_classes(const RgbImage& image, const RgbImage& mask, const std::string& what);
vision_fw::Lut empty_lut();

}  // namespace vision
}  // namespace host

// The colour a trace's sides have (thesis 11.1: "the color information is
// additionally used to recognize different objects"): a pixel's RGB to one
// of the field's colour classes by fixed boxes, wide enough for the
// simulated camera's nominal colours (docs/camera.md) and the HULKs frames
// under a hall's light. Not a calibrated LUT: GVG needs only to tell the
// two sides of an edge apart.
#pragma once
#include <cstdint>

namespace host {
namespace shape {

enum class Colour : uint8_t { kUnknown, kGreen, kWhite, kOrange, kYellow, kBlue, kBlack, kCount };

const char* colour_name(Colour c);

inline Colour colour_of_rgb(uint8_t r, uint8_t g, uint8_t b) {
  int y = (77 * r + 150 * g + 29 * b) >> 8;
  int mx = r > g ? (r > b ? r : b) : (g > b ? g : b), mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
  int chroma = mx - mn;
  if (y >= 160 && chroma < 60) return Colour::kWhite;
  if (y < 45) return Colour::kBlack;
  if (g > r + 12 && g > b + 12) return Colour::kGreen;
  if (r > 150 && g > 150 && b < r - 100) return Colour::kYellow;
  if (r > 150 && r > g + 60 && b < 100) return Colour::kOrange;
  if (b > r + 60 && b > g + 20) return Colour::kBlue;
  return Colour::kUnknown;
}

}  // namespace shape
}  // namespace host

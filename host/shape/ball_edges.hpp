// The ball detector's edge image (thesis 11.2.2-11.2.3, fig. 11.9's first
// stages): the luma smoothed by a 3x3 binomial kernel, Sobel gradients,
// non-maxima suppression along the gradient as in Canny, a magnitude
// threshold, and each remaining pixel's 360-degree gradient direction in
// one of 18 bins of 20 degrees.
#pragma once
#include <cstdint>
#include <vector>
#include "host/shape/image.hpp"

namespace host {
namespace shape {

constexpr int kOrientationBins = 18;
constexpr uint8_t kNoEdge = 0xFF;

struct BallEdgeOptions {
  bool smooth = true;
  int threshold = 60;  // |gx| + |gy| of the Sobel pair on the smoothed luma
};

struct OrientationImage {
  int width = 0, height = 0;
  std::vector<uint8_t> bin;  // 0..17, or kNoEdge
  int64_t edge_pixels = 0;
  uint8_t at(int x, int y) const { return bin[static_cast<size_t>(y) * width + x]; }
};

// The bin of a gradient direction: atan2(gy, gx) in [0, 360) / 20.
int orientation_bin(int gx, int gy);

OrientationImage ball_edges(const GreyImage& luma, const BallEdgeOptions& options);

}  // namespace shape
}  // namespace host

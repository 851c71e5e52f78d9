// The ball detector's edge image (thesis 11.2.2-11.2.3, fig. 11.9's first
// stages): each channel smoothed by a 3x3 binomial kernel, Sobel
// gradients, per pixel the channel whose gradient is the strongest (10.2.3:
// "an edge is not only the result of a sudden intensity change but also a
// color change"; an orange ball on green is a small step in luma and a
// large one in red), non-maxima suppression along the gradient as in
// Canny, a magnitude threshold, and each remaining pixel's 360-degree
// gradient direction in one of 18 bins of 20 degrees.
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
  bool colour = true;  // the strongest of R, G, B; false: luma only
  int threshold = 100;  // |gx| + |gy| of the Sobel pair on the smoothed luma (a luma step of about 25)
};

struct OrientationImage {
  int width = 0, height = 0;
  std::vector<uint8_t> bin;  // 0..17, or kNoEdge
  int64_t edge_pixels = 0;
  uint8_t at(int x, int y) const { return bin[static_cast<size_t>(y) * width + x]; }
};

// The bin of a gradient direction: atan2(gy, gx) in [0, 360) / 20.
int orientation_bin(int gx, int gy);

OrientationImage ball_edges(const RgbImage& image, const BallEdgeOptions& options);

}  // namespace shape
}  // namespace host

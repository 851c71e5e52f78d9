// The histogram integral image (thesis 11.2.4, fig. 11.12): 18 channels a
// pixel, I(x, y) the edge-orientation histogram of the rectangle from the
// origin to (x, y), built in one scan by eq. 11.8/11.9, so any window's
// histogram is two additions and one subtraction a bin (eq. 11.10).
#pragma once
#include <array>
#include <cstdint>
#include <vector>
#include "host/shape/ball_edges.hpp"

namespace host {
namespace shape {

using Histogram = std::array<int32_t, kOrientationBins>;

class HistogramIntegral {
 public:
  explicit HistogramIntegral(const OrientationImage& edges);
  int width() const { return width_; }
  int height() const { return height_; }
  // The histogram of the pixels x0 <= x < x1, y0 <= y < y1; the window is
  // clipped to the image (nothing outside it is an edge).
  Histogram window(int x0, int y0, int x1, int y1) const;

 private:
  // (width + 1) x (height + 1) entries: row 0 and column 0 are zero, so
  // entry (x, y) covers the pixels [0, x) x [0, y).
  const int32_t* at(int x, int y) const { return &table_[(static_cast<size_t>(y) * (width_ + 1) + x) * kOrientationBins]; }
  int width_, height_;
  std::vector<int32_t> table_;
};

}  // namespace shape
}  // namespace host

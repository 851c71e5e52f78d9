#include "host/shape/histogram_integral.hpp"

#include <algorithm>

namespace host {
namespace shape {

HistogramIntegral::HistogramIntegral(const OrientationImage& edges)
    : width_(edges.width), height_(edges.height),
      table_(static_cast<size_t>(edges.width + 1) * (edges.height + 1) * kOrientationBins, 0) {
  const size_t stride = static_cast<size_t>(width_ + 1) * kOrientationBins;
  for (int y = 0; y < height_; ++y) {
    int32_t line[kOrientationBins] = {};  // S of eq. 11.8: the histogram of this line so far
    const int32_t* above = &table_[static_cast<size_t>(y) * stride];
    int32_t* here = &table_[static_cast<size_t>(y + 1) * stride];
    for (int x = 0; x < width_; ++x) {
      uint8_t bin = edges.at(x, y);
      if (bin != kNoEdge) ++line[bin];
      const int32_t* a = above + static_cast<size_t>(x + 1) * kOrientationBins;
      int32_t* out = here + static_cast<size_t>(x + 1) * kOrientationBins;
      for (int k = 0; k < kOrientationBins; ++k) out[k] = a[k] + line[k];  // eq. 11.9
    }
  }
}

Histogram HistogramIntegral::window(int x0, int y0, int x1, int y1) const {
  x0 = std::clamp(x0, 0, width_), x1 = std::clamp(x1, 0, width_);
  y0 = std::clamp(y0, 0, height_), y1 = std::clamp(y1, 0, height_);
  Histogram h{};
  if (x1 <= x0 || y1 <= y0) return h;
  const int32_t *a = at(x0, y0), *b = at(x1, y1), *c = at(x1, y0), *d = at(x0, y1);
  for (int k = 0; k < kOrientationBins; ++k) h[k] = a[k] + b[k] - (c[k] + d[k]);  // eq. 11.10
  return h;
}

}  // namespace shape
}  // namespace host

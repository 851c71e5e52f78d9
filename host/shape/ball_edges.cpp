#include "host/shape/ball_edges.hpp"

#include <cmath>
#include <cstdlib>

namespace host {
namespace shape {

int orientation_bin(int gx, int gy) {
  double degrees = std::atan2(static_cast<double>(gy), static_cast<double>(gx)) * (180.0 / 3.14159265358979323846);
  if (degrees < 0) degrees += 360;
  int bin = static_cast<int>(degrees / (360.0 / kOrientationBins));
  return bin >= kOrientationBins ? kOrientationBins - 1 : bin;
}

namespace {

// One channel (or the luma) smoothed: [1 2 1] x [1 2 1] / 16, the border as it is.
std::vector<int> smoothed(const std::vector<int>& in, int w, int h, bool smooth) {
  if (!smooth) return in;
  std::vector<int> t(in), s(in);
  for (int y = 0; y < h; ++y)
    for (int x = 1; x + 1 < w; ++x) t[y * w + x] = in[y * w + x - 1] + 2 * in[y * w + x] + in[y * w + x + 1];
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) s[y * w + x] = (t[(y - 1) * w + x] + 2 * t[y * w + x] + t[(y + 1) * w + x] + 8) / 16;
  return s;
}

}  // namespace

OrientationImage ball_edges(const RgbImage& image, const BallEdgeOptions& o) {
  const int w = image.width, h = image.height;
  const size_t n = static_cast<size_t>(w) * h;
  OrientationImage out;
  out.width = w, out.height = h;
  out.bin.assign(n, kNoEdge);
  if (w < 5 || h < 5) return out;
  std::vector<std::vector<int>> planes;
  if (o.colour) {
    for (int c = 0; c < 3; ++c) {
      std::vector<int> p(n);
      for (size_t i = 0; i < n; ++i) p[i] = image.rgb[3 * i + c];
      planes.push_back(smoothed(p, w, h, o.smooth));
    }
  } else {
    const GreyImage luma = luma_of(image);
    planes.push_back(smoothed(std::vector<int>(luma.value.begin(), luma.value.end()), w, h, o.smooth));
  }
  std::vector<int16_t> gx(n, 0), gy(n, 0);
  std::vector<int32_t> mag(n, 0);
  for (const std::vector<int>& s : planes) {
    for (int y = 1; y + 1 < h; ++y) {
      for (int x = 1; x + 1 < w; ++x) {
        const int* a = &s[(y - 1) * w + x];
        const int* b = &s[y * w + x];
        const int* c = &s[(y + 1) * w + x];
        int dx = (a[1] + 2 * b[1] + c[1]) - (a[-1] + 2 * b[-1] + c[-1]);
        int dy = (c[-1] + 2 * c[0] + c[1]) - (a[-1] + 2 * a[0] + a[1]);
        size_t i = static_cast<size_t>(y) * w + x;
        int m = std::abs(dx) + std::abs(dy);
        if (m > mag[i]) gx[i] = static_cast<int16_t>(dx), gy[i] = static_cast<int16_t>(dy), mag[i] = m;
      }
    }
  }
  // Non-maxima suppression along the gradient, quantised to 4 directions
  // (Canny [78]); ties go to the first pixel so a plateau keeps one.
  for (int y = 2; y + 2 < h; ++y) {
    for (int x = 2; x + 2 < w; ++x) {
      size_t i = static_cast<size_t>(y) * w + x;
      int m = mag[i];
      if (m < o.threshold) continue;
      int ax = std::abs(gx[i]), ay = std::abs(gy[i]);
      long step;
      if (12 * ay < 5 * ax) step = 1;                    // horizontal gradient
      else if (12 * ax < 5 * ay) step = w;               // vertical
      else if ((gx[i] > 0) == (gy[i] > 0)) step = w + 1;  // down-right diagonal
      else step = w - 1;                                 // down-left
      if (m < mag[i - step] || m <= mag[i + step]) continue;
      out.bin[i] = static_cast<uint8_t>(orientation_bin(gx[i], gy[i]));
      ++out.edge_pixels;
    }
  }
  return out;
}

}  // namespace shape
}  // namespace host

// GVG's first pass (thesis 11.1.1-11.1.2, fig. 11.4): one scan of the luma
// image computes each pixel's gradient (Roberts or Sobel, 360 degrees) and
// accumulates the edge pixels of each grid cell into its edge
// representers: a pixel joins the first ER whose mean direction is within
// the join angle (integer inner and cross products, eq. 11.4/11.5), else
// the second, else it is dropped; an empty ER takes the first pixel met.
#pragma once
#include <cstdint>
#include <vector>
#include "host/shape/gvg_options.hpp"
#include "host/shape/image.hpp"

namespace host {
namespace shape {

constexpr int kErsPerCell = 2;  // 11.1.2: two ERs separate a line's two edges and most corners

// Sums of an ER's pixels: positions (in half pixels of the full
// resolution, the gradient's centre; pixel x's centre is x) and gradient
// vectors (so stronger pixels weigh more in the direction).
struct EdgeRepresenter {
  int64_t sum_x = 0, sum_y = 0;  // half pixels
  int64_t gx = 0, gy = 0;  // the summed gradient: its direction is the mean direction
  int32_t pixels = 0;
  double x() const { return static_cast<double>(sum_x) / (2.0 * pixels); }
  double y() const { return static_cast<double>(sum_y) / (2.0 * pixels); }
  // The edge vector, eq. 11.1: the gradient turned by +90 degrees.
  int64_t ex() const { return -gy; }
  int64_t ey() const { return gx; }
};

struct ScanStats {
  int64_t rows_scanned = 0;
  int64_t pixels_scanned = 0;
  int64_t edge_pixels = 0;
};

struct CellGrid {
  int cols = 0, rows = 0, cell_size = 16;
  bool overlapped = false;
  std::vector<EdgeRepresenter> ers;  // kErsPerCell per cell, row-major cells
  ScanStats stats;
  const EdgeRepresenter& er(int col, int row, int k) const {
    return ers[(static_cast<size_t>(row) * cols + col) * kErsPerCell + k];
  }
};

// Angle thresholds as eq. 11.5 uses them: tan(thr) in 1/1024 units.
int64_t tan_q10(double degrees);
// Eq. 11.5 with eq. 11.4's sign: the angle between (ax, ay) and (bx, by) is
// under thr (dot > 0 and |cross| < dot tan(thr)). Four multiplications.
inline bool within_angle(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t tan_thr_q10) {
  int64_t dot = ax * bx + ay * by;
  if (dot <= 0) return false;
  int64_t cross = ax * by - ay * bx;
  if (cross < 0) cross = -cross;
  return cross * 1024 < dot * tan_thr_q10;
}

// The scan. Throws std::invalid_argument on an image smaller than 3x3 or a
// cell size under 2.
CellGrid accumulate_cells(const GreyImage& luma, const GvgOptions& options);

}  // namespace shape
}  // namespace host

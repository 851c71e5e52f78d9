#include "host/shape/gvg_cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace host {
namespace shape {
namespace {

struct Accumulator {
  std::vector<EdgeRepresenter>& ers;
  int64_t tan_join;
  // Fig. 11.4 for one edge pixel and one cell.
  void add(size_t cell, int x, int y, int gx, int gy) {
    EdgeRepresenter* er = &ers[cell * kErsPerCell];
    for (int k = 0; k < kErsPerCell; ++k, ++er) {
      if (er->pixels == 0 || within_angle(er->gx, er->gy, gx, gy, tan_join)) {
        er->sum_x += x, er->sum_y += y, er->gx += gx, er->gy += gy, ++er->pixels;
        return;
      }
    }
  }
};

// The cells whose window holds coordinate c: one (its own) on the plain
// grid; on the overlapped grid a cell i covers [i s - s/2, i s + 3s/2), so
// two. Returned as first and count.
struct CellSpan {
  int16_t first, count;
};

std::vector<CellSpan> cell_spans(int length, int cell, int cells, bool overlapped) {
  std::vector<CellSpan> spans(length);
  for (int c = 0; c < length; ++c) {
    if (!overlapped) {
      spans[c] = {static_cast<int16_t>(c / cell), 1};
      continue;
    }
    int hi = (c + cell / 2) / cell, lo = hi - 1;
    lo = std::max(lo, 0), hi = std::min(hi, cells - 1);
    spans[c] = {static_cast<int16_t>(lo), static_cast<int16_t>(hi - lo + 1)};
  }
  return spans;
}

uint32_t xorshift32(uint32_t& s) {
  s ^= s << 13, s ^= s >> 17, s ^= s << 5;
  return s;
}

}  // namespace

int64_t tan_q10(double degrees) {
  return static_cast<int64_t>(std::lround(std::tan(degrees * 3.14159265358979323846 / 180.0) * 1024));
}

CellGrid accumulate_cells(const GreyImage& luma, const GvgOptions& o) {
  const int w = luma.width, h = luma.height;
  if (w < 3 || h < 3) throw std::invalid_argument("GVG: the image is smaller than 3x3");
  if (o.cell_size < 2) throw std::invalid_argument("GVG: the cell size is under 2");
  CellGrid grid;
  grid.cell_size = o.cell_size;
  grid.cols = (w + o.cell_size - 1) / o.cell_size;
  grid.rows = (h + o.cell_size - 1) / o.cell_size;
  grid.overlapped = o.overlapped_grid;
  grid.ers.assign(static_cast<size_t>(grid.cols) * grid.rows * kErsPerCell, EdgeRepresenter{});
  Accumulator acc{grid.ers, tan_q10(o.join_angle_deg)};
  const std::vector<CellSpan> col_span = cell_spans(w, o.cell_size, grid.cols, o.overlapped_grid);
  const std::vector<CellSpan> row_span = cell_spans(h, o.cell_size, grid.rows, o.overlapped_grid);

  const bool sobel = o.gradient == GradientOperator::kSobel;
  const int step = o.optimise.quarter_resolution ? 2 : 1;
  // Roberts reads rows y and y+step; Sobel y-step..y+step. x likewise.
  const int lo = sobel ? step : 0, hi_x = w - step, hi_y = h - step;
  // Thresholds compare |gx| + |gy| of Roberts' a, b (see below); Sobel's
  // pair is twice as large for the same step.
  const int threshold = sobel ? 2 * o.edge_threshold : o.edge_threshold;
  int y_start = lo;
  if (o.optimise.horizon_skip && o.horizon_row > y_start) y_start = o.horizon_row;
  const bool circle = o.optimise.circle_skip && o.circle_radius > 0;
  // Eq. 11.6: skip line Y when r < Y / 640, for a 480-line frame; other
  // heights scale the 640 with them.
  const double skip_scale = 480.0 / (640.0 * h);
  uint32_t rng = o.random_seed ? o.random_seed : 1;
  const uint8_t* p = luma.value.data();

  for (int y = y_start; y < hi_y; y += step) {
    if (o.optimise.random_line_skip && xorshift32(rng) * (1.0 / 4294967296.0) < y * skip_scale) continue;
    int x0 = lo, x1 = hi_x;
    if (circle) {
      double dy = y + 0.5 - o.circle_y;
      if (std::fabs(dy) >= o.circle_radius) continue;
      double half = std::sqrt(o.circle_radius * o.circle_radius - dy * dy);
      x0 = std::max(x0, static_cast<int>(std::ceil(o.circle_x - half)));
      x1 = std::min(x1, static_cast<int>(o.circle_x + half) - step + 1);
      if (o.optimise.quarter_resolution) x0 += x0 & 1;  // keep the same columns in every row
      if (x0 >= x1) continue;
    }
    ++grid.stats.rows_scanned;
    grid.stats.pixels_scanned += (x1 - x0 + step - 1) / step;
    const uint8_t* r0 = p + static_cast<size_t>(y) * w;  // this row
    const uint8_t* r1 = r0 + static_cast<size_t>(step) * w;  // the row below
    const uint8_t* rm = r0 - (sobel ? static_cast<size_t>(step) * w : 0);  // the row above (Sobel)
    const CellSpan rs = row_span[y];
    for (int x = x0; x < x1; x += step) {
      int gx, gy, magnitude;
      if (!sobel) {
        // Eq. 10.1/10.2 at the scan's stride: the two diagonal differences,
        // then eq. 11.2's rotation into image axes (up to a factor sqrt 2).
        int a = r1[x + step] - r0[x], b = r0[x + step] - r1[x];
        magnitude = std::abs(a) + std::abs(b);
        if (magnitude < threshold) continue;
        gx = a + b, gy = a - b;
      } else {
        gx = (rm[x + step] + 2 * r0[x + step] + r1[x + step]) - (rm[x - step] + 2 * r0[x - step] + r1[x - step]);
        gy = (r1[x - step] + 2 * r1[x] + r1[x + step]) - (rm[x - step] + 2 * rm[x] + rm[x + step]);
        magnitude = std::abs(gx) + std::abs(gy);
        if (magnitude < threshold) continue;
      }
      ++grid.stats.edge_pixels;
      // The gradient's centre in half pixels: the 2x2 block's middle for
      // Roberts, the pixel for Sobel (pixel x's centre is x).
      const int px = sobel ? 2 * x : 2 * x + step, py = sobel ? 2 * y : 2 * y + step;
      const CellSpan cs = col_span[x];
      for (int j = 0; j < rs.count; ++j)
        for (int i = 0; i < cs.count; ++i)
          acc.add(static_cast<size_t>(rs.first + j) * grid.cols + cs.first + i, px, py, gx, gy);
    }
  }
  return grid;
}

}  // namespace shape
}  // namespace host

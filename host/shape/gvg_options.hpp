// The switches and thresholds of gradient vector griding (thesis 11.1).
// Defaults are the thesis's robot set-up (table 11.1's last row) for a
// 640x480 frame; docs/shape_vision.md says where each number comes from.
#pragma once
#include <cstdint>

namespace host {
namespace shape {

enum class GradientOperator {
  kRoberts,  // the 2x2 diagonal differences of eq. 10.1/10.2, turned by eq. 11.2
  kSobel,    // the 3x3 Sobel pair, eq. 11.1 for the edge vector
};

// Table 11.1's four optimisations, each switchable.
struct GvgOptimisations {
  bool quarter_resolution = true;  // every other pixel of every other line (Bayer: 1/4 of the data is real)
  bool horizon_skip = true;        // start at GvgOptions::horizon_row
  bool circle_skip = true;         // skip what lies outside GvgOptions' image circle (fish-eye)
  bool random_line_skip = true;    // skip line Y when r < Y / 640 (eq. 11.6)
};

struct GvgOptions {
  GradientOperator gradient = GradientOperator::kRoberts;
  GvgOptimisations optimise;
  int cell_size = 16;              // 40x30 cells on 640x480 (11.1.5)
  bool overlapped_grid = false;    // each cell also covers half of each neighbour (11.1.2)
  // An edge pixel: |gx| + |gy| (Manhattan, as 10.2.3) at least this, in
  // luma steps of the operator's raw output.
  int edge_threshold = 40;
  // Eq. 11.5's angle for joining a pixel to an edge representer (fig. 11.4).
  double join_angle_deg = 40;
  // Fig. 11.5's two tests: neighbour ERs in the same direction, and the
  // vector joining them along both their edges.
  double same_direction_deg = 45;
  double connecting_angle_deg = 40;
  // An ER with fewer pixels than this (scanned ones) is left out.
  int min_er_pixels = 4;
  // Traces with fewer ERs than this are not reported.
  int min_trace_ers = 3;
  // Over-horizon skip: the scan starts at this full-resolution row (the
  // horizon's top-most point, from the IMU or the camera matrix); -1: none.
  int horizon_row = -1;
  // Out-of-circle skip: the fish-eye's image circle (centre, radius in
  // pixels); radius <= 0: none.
  double circle_x = 0, circle_y = 0, circle_radius = 0;
  // Random line skip's generator (xorshift32), so runs repeat.
  uint32_t random_seed = 2010;
};

}  // namespace shape
}  // namespace host

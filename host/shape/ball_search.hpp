// Ball detection by edge-orientation histograms (thesis 11.2, fig. 11.9):
// the overlapped binary search of algorithm 2 over windows of the
// histogram integral image, a memo table for the windows the overlap
// reaches twice, the depth limit, then the outlier tests 11.11 (uniform
// histogram) and 11.12 (edge count against the window's size), and ours:
// the outline's gradients point along the radius.
#pragma once
#include <cstdint>
#include <vector>
#include "host/shape/ball_edges.hpp"
#include "host/shape/histogram_integral.hpp"
#include "host/shape/image.hpp"

namespace host {
namespace shape {

struct BallOptions {
  BallEdgeOptions edges;
  int max_zero_bins = 0;    // 11.2.3: zeros a window's histogram may have and still hold a ball
  int max_level = 5;        // algorithm 2: "if level > 5 return false"
  int min_window = 8;       // pixels: no window smaller than the smallest ball
  double alpha = 0.6;       // eq. 11.11: sigma < alpha mu
  double beta = 0.35;       // eq. 11.12: pi/2 d (1 - beta) < n < 4 d (1 + beta)
  // Not in the thesis: of the edge pixels on the candidate's outer ring,
  // at least this share has a gradient within one bin of the radius (in
  // or out). Chance is 6 bins of 18, a third; a ball's outline is radial.
  double min_radial = 0.55;
  bool outlier_tests = true;
  // A ball lies on the carpet: a candidate wholly above the horizon's
  // top-most row is dropped (11.1.5's over-horizon argument); -1: none.
  int horizon_row = -1;
};

struct BallCandidate {
  int x = 0, y = 0, size = 0;  // the window: top-left corner and side, pixels
  int level = 0;
  int edge_pixels = 0;         // n of eq. 11.12
  double uniformity = 0;       // sigma / mu of eq. 11.11
  // From the window's edge pixels: their centroid, and the distance from it
  // that 80 % of them are within (the ball's own markings lie inside).
  double centre_x = 0, centre_y = 0, radius = 0;
  // The share of the edge pixels between 0.6 and 1.3 radii whose gradient
  // is radial within one bin (min_radial's measure).
  double radial = 0;
};

struct BallResult {
  std::vector<BallCandidate> candidates;  // after the outlier tests and merging, best first
  int raw_candidates = 0;                 // pushed by algorithm 2, before the outlier tests
  int calls = 0;                          // references to search_ball, memo hits included (fig. 11.14)
  int windows_evaluated = 0;              // of those, the ones whose histogram was computed
  int64_t edge_pixels = 0;
};

BallResult detect_balls(const RgbImage& image, const BallOptions& options);
// The search on an edge image already made (the bench times the stages apart).
BallResult search_balls(const OrientationImage& edges, const HistogramIntegral& integral, const BallOptions& options);

}  // namespace shape
}  // namespace host

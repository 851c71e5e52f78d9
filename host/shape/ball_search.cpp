#include "host/shape/ball_search.hpp"

#include <algorithm>
#include <cmath>

namespace host {
namespace shape {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Windows of level L are side s = root / 2^L. A window's 9 sub-windows are
// of side s/2 at offsets 0, s/4, s/2 (fig. 11.13b), so level L's windows
// sit on a grid of half their side: 2^(L+1) - 1 positions an axis, and the
// sub-windows of (kx, ky) are (2 kx + i, 2 ky + j), i, j in 0..2. Siblings
// of neighbouring parents coincide: the memo table's work.
class Search {
 public:
  Search(const HistogramIntegral& integral, const BallOptions& o, int root) : integral_(integral), o_(o), root_(root) {
    for (int level = 0; level <= o.max_level + 1; ++level) {
      int n = positions(level);
      memo_.emplace_back(static_cast<size_t>(n) * n, kUnseen);
    }
  }

  // Algorithm 2, with the memo answering a repeated window with its stored
  // result (11.2.5's text; the listing's "return true" would let a
  // rejected window vouch for its parent).
  bool search_ball(int level, int kx, int ky) {
    ++result.calls;
    int8_t& memo = memo_[level][static_cast<size_t>(ky) * positions(level) + kx];
    if (memo != kUnseen) return memo == kTrue;
    memo = kFalse;
    const int side = root_ >> level, step = side / 2, x = kx * step, y = ky * step;
    ++result.windows_evaluated;
    const Histogram h = integral_.window(x, y, x + side, y + side);
    int zeros = 0;
    for (int32_t c : h) zeros += c == 0;
    if (zeros > o_.max_zero_bins) return false;
    if (level > o_.max_level || side < o_.min_window) return false;
    bool found = false;
    if ((side >> 1) >= o_.min_window && level + 1 <= o_.max_level + 1)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) found = search_ball(level + 1, 2 * kx + i, 2 * ky + j) || found;
    if (!found) push_candidate(level, x, y, side, h);
    memo = kTrue;
    return true;
  }

  BallResult result;

 private:
  static constexpr int8_t kUnseen = 0, kFalse = 1, kTrue = 2;
  static int positions(int level) { return (2 << level) - 1; }

  void push_candidate(int level, int x, int y, int side, const Histogram& h) {
    ++result.raw_candidates;
    BallCandidate c;
    c.x = x, c.y = y, c.size = side, c.level = level;
    double sum = 0, sum2 = 0;
    for (int32_t v : h) sum += v, sum2 += static_cast<double>(v) * v;
    const double mu = sum / kOrientationBins, var = sum2 / kOrientationBins - mu * mu;
    c.edge_pixels = static_cast<int>(sum);
    if (o_.horizon_row >= 0 && y + side <= o_.horizon_row) return;
    c.uniformity = mu > 0 ? std::sqrt(std::max(var, 0.0)) / mu : 1e9;
    if (o_.outlier_tests) {
      if (!(c.uniformity < o_.alpha)) return;  // eq. 11.11
      const double d = side, n = sum;
      if (!(kPi / 2 * d * (1 - o_.beta) < n && n < 4 * d * (1 + o_.beta))) return;  // eq. 11.12
    }
    result.candidates.push_back(c);
  }

  const HistogramIntegral& integral_;
  const BallOptions& o_;
  int root_;
  std::vector<std::vector<int8_t>> memo_;
};

// The centroid of the window's edge pixels and the radius 80 % lie within.
void refine(const OrientationImage& edges, BallCandidate& c) {
  std::vector<std::pair<int, int>> pts;
  const int x1 = std::min(c.x + c.size, edges.width), y1 = std::min(c.y + c.size, edges.height);
  double sx = 0, sy = 0;
  for (int y = std::max(c.y, 0); y < y1; ++y)
    for (int x = std::max(c.x, 0); x < x1; ++x)
      if (edges.at(x, y) != kNoEdge) pts.emplace_back(x, y), sx += x, sy += y;
  if (pts.empty()) return;
  c.centre_x = sx / pts.size(), c.centre_y = sy / pts.size();
  std::vector<double> r;
  r.reserve(pts.size());
  for (auto& p : pts) r.push_back(std::hypot(p.first - c.centre_x, p.second - c.centre_y));
  std::vector<double> sorted = r;
  auto k = sorted.begin() + static_cast<long>(0.8 * (sorted.size() - 1));
  std::nth_element(sorted.begin(), k, sorted.end());
  c.radius = *k;
  // Radial agreement: of the edge pixels on the outer ring, the share whose
  // gradient bin is within one of the radial direction's (in or out).
  int ring = 0, radial = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (r[i] < 0.6 * c.radius || r[i] > 1.3 * c.radius) continue;
    ++ring;
    const int bin = edges.at(pts[i].first, pts[i].second);
    const int out = orientation_bin(static_cast<int>(std::lround(16 * (pts[i].first - c.centre_x))),
                                    static_cast<int>(std::lround(16 * (pts[i].second - c.centre_y))));
    for (int towards : {out, (out + kOrientationBins / 2) % kOrientationBins}) {
      int d = std::abs(bin - towards);
      d = std::min(d, kOrientationBins - d);
      if (d <= 1) {
        ++radial;
        break;
      }
    }
  }
  c.radial = ring ? static_cast<double>(radial) / ring : 0;
}

// Candidates whose windows overlap are one object: keep the most uniform.
std::vector<BallCandidate> merge(std::vector<BallCandidate> all) {
  std::sort(all.begin(), all.end(), [](const BallCandidate& a, const BallCandidate& b) { return a.uniformity < b.uniformity; });
  std::vector<BallCandidate> kept;
  for (const BallCandidate& c : all) {
    bool same = false;
    for (const BallCandidate& k : kept)
      same = same || (c.x < k.x + k.size && k.x < c.x + c.size && c.y < k.y + k.size && k.y < c.y + c.size);
    if (!same) kept.push_back(c);
  }
  return kept;
}

}  // namespace

BallResult search_balls(const OrientationImage& edges, const HistogramIntegral& integral, const BallOptions& o) {
  // The root window: a square over the whole image whose side halves to
  // whole pixels down to the deepest level's half side.
  const int unit = 2 << (o.max_level + 1);
  const int root = (std::max(edges.width, edges.height) + unit - 1) / unit * unit;
  Search search(integral, o, root);
  search.search_ball(0, 0, 0);
  BallResult result = search.result;
  std::vector<BallCandidate> kept;
  for (BallCandidate& c : result.candidates) {
    refine(edges, c);
    if (!o.outlier_tests || c.radial >= o.min_radial) kept.push_back(c);
  }
  result.candidates = merge(std::move(kept));
  result.edge_pixels = edges.edge_pixels;
  return result;
}

BallResult detect_balls(const RgbImage& image, const BallOptions& o) {
  OrientationImage edges = ball_edges(image, o.edges);
  HistogramIntegral integral(edges);
  return search_balls(edges, integral, o);
}

}  // namespace shape
}  // namespace host

#include "host/shape/gvg_graph.hpp"

#include <cstdlib>

namespace host {
namespace shape {
namespace {

// The 8 neighbours counter-clockwise from +x (image y down, so "counter-
// clockwise" as seen on screen is clockwise in maths; only the order matters).
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Which of the 8 neighbour directions a vector points to (22.5-degree
// sectors, integer: tan 22.5 ~ 5/12).
int octant(int64_t x, int64_t y) {
  int64_t ax = std::llabs(x), ay = std::llabs(y);
  if (12 * ay < 5 * ax) return x > 0 ? 0 : 4;
  if (12 * ax < 5 * ay) return y > 0 ? 2 : 6;
  if (x > 0) return y > 0 ? 1 : 7;
  return y > 0 ? 3 : 5;
}

// Neighbours nearest the edge's own direction first: 0, +1, -1, +2, -2, ...
constexpr int kOrder[8] = {0, 1, -1, 2, -2, 3, -3, 4};

}  // namespace

ConnectionGraph connect_cells(const CellGrid& grid, const GvgOptions& o) {
  const size_t n = grid.ers.size();
  ConnectionGraph graph;
  graph.outbound.assign(n, -1);
  graph.inbound.assign(n, 0);
  graph.valid.assign(n, 0);
  // Positions in 1/16 pixel, so the connecting vector is integer.
  std::vector<int64_t> px(n), py(n);
  for (size_t i = 0; i < n; ++i) {
    const EdgeRepresenter& er = grid.ers[i];
    if (er.pixels < o.min_er_pixels) continue;
    graph.valid[i] = 1;
    px[i] = er.sum_x * 8 / er.pixels;
    py[i] = er.sum_y * 8 / er.pixels;
  }
  const int64_t tan_same = tan_q10(o.same_direction_deg), tan_connect = tan_q10(o.connecting_angle_deg);
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      for (int k = 0; k < kErsPerCell; ++k) {
        const int a = (row * grid.cols + col) * kErsPerCell + k;
        if (!graph.valid[a]) continue;
        const EdgeRepresenter& ea = grid.ers[a];
        const int heading = octant(ea.ex(), ea.ey());
        // Fig. 11.5's inner loop: it stops at the first connection.
        for (int t = 0; t < 8 && graph.outbound[a] < 0; ++t) {
          const int d = (heading + kOrder[t] + 8) % 8, c = col + kDx[d], r = row + kDy[d];
          if (c < 0 || r < 0 || c >= grid.cols || r >= grid.rows) continue;
          for (int kb = 0; kb < kErsPerCell; ++kb) {
            const int b = (r * grid.cols + c) * kErsPerCell + kb;
            if (!graph.valid[b] || graph.inbound[b]) continue;  // in-degree at most one
            const EdgeRepresenter& eb = grid.ers[b];
            if (!within_angle(ea.gx, ea.gy, eb.gx, eb.gy, tan_same)) continue;  // same direction
            const int64_t vx = px[b] - px[a], vy = py[b] - py[a];  // the connecting vector
            if (!within_angle(ea.ex(), ea.ey(), vx, vy, tan_connect)) continue;
            if (!within_angle(eb.ex(), eb.ey(), vx, vy, tan_connect)) continue;
            graph.outbound[a] = b;
            graph.inbound[b] = 1;
            break;
          }
        }
      }
    }
  }
  return graph;
}

std::vector<ErChain> extract_traces(const ConnectionGraph& graph, int min_ers) {
  std::vector<ErChain> traces;
  std::vector<char> visited(graph.outbound.size(), 0);
  for (size_t i = 0; i < graph.outbound.size(); ++i) {
    if (!graph.valid[i] || graph.inbound[i]) continue;  // a source: nobody points to it
    ErChain chain;
    // Loops cannot reach here from a source, but a visited mark keeps the walk finite regardless.
    for (int j = static_cast<int>(i); j >= 0 && !visited[j]; j = graph.outbound[j]) {
      visited[j] = 1;
      chain.push_back(j);
    }
    if (static_cast<int>(chain.size()) >= min_ers) traces.push_back(std::move(chain));
  }
  return traces;
}

}  // namespace shape
}  // namespace host

// GVG's second and third passes on the cell grid: the connection graph of
// fig. 11.5 (neighbour ERs in the same direction whose connecting vector
// runs along both their edges; out-degree and in-degree at most one) and
// the edge traces of fig. 11.7 (from each source, an ER nobody points to,
// along the outbound links).
#pragma once
#include <vector>
#include "host/shape/gvg_cells.hpp"

namespace host {
namespace shape {

struct ConnectionGraph {
  // Per ER of the grid (same index as CellGrid::ers): the ER it connects
  // to, -1 for none; whether another connects to it.
  std::vector<int> outbound;
  std::vector<char> inbound;
  std::vector<char> valid;  // the ER has at least min_er_pixels
};

ConnectionGraph connect_cells(const CellGrid& grid, const GvgOptions& options);

// A chain of ERs (indices into CellGrid::ers), source first.
using ErChain = std::vector<int>;
std::vector<ErChain> extract_traces(const ConnectionGraph& graph, int min_ers);

}  // namespace shape
}  // namespace host

// Gradient vector griding (thesis 11.1, fig. 11.1): cells of edge
// representers from one scan (gvg_cells), their connection graph and edge
// traces (gvg_graph), then colour on each trace's two sides to tell field
// lines, goals and the ball apart (trace_colour). The one entry point.
#pragma once
#include <vector>
#include "host/shape/colour_class.hpp"
#include "host/shape/gvg_cells.hpp"
#include "host/shape/gvg_graph.hpp"
#include "host/shape/image.hpp"

namespace host {
namespace shape {

enum class TraceKind { kLine, kGoal, kBall, kOther };
const char* trace_kind_name(TraceKind k);

struct Point2 {
  double x, y;
};

struct EdgeTrace {
  std::vector<Point2> points;  // the ERs' positions along the edge, source first
  Colour bright_side = Colour::kUnknown, dark_side = Colour::kUnknown;  // where the gradient points, and behind
  TraceKind kind = TraceKind::kOther;
  // A line's middle next to each point (the edge moved half the line's
  // width into the white), and the mean width; empty for other kinds.
  std::vector<Point2> centre;
  double width_px = 0;
};

struct GvgResult {
  CellGrid grid;
  ConnectionGraph graph;
  std::vector<EdgeTrace> traces;
};

// `image` gives the colours, `luma` the gradients (the same size).
// Throws std::invalid_argument on sizes that do not match.
GvgResult run_gvg(const RgbImage& image, const GreyImage& luma, const GvgOptions& options);

}  // namespace shape
}  // namespace host

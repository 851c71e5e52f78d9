#include "host/shape/gvg.hpp"

#include <stdexcept>
#include "host/shape/trace_colour.hpp"

namespace host {
namespace shape {

const char* trace_kind_name(TraceKind k) {
  switch (k) {
    case TraceKind::kLine: return "line";
    case TraceKind::kGoal: return "goal";
    case TraceKind::kBall: return "ball";
    default: return "other";
  }
}

GvgResult run_gvg(const RgbImage& image, const GreyImage& luma, const GvgOptions& options) {
  if (image.width != luma.width || image.height != luma.height)
    throw std::invalid_argument("GVG: the colour and luma images differ in size");
  GvgResult result;
  result.grid = accumulate_cells(luma, options);
  result.graph = connect_cells(result.grid, options);
  for (const ErChain& chain : extract_traces(result.graph, options.min_trace_ers)) {
    EdgeTrace trace;
    trace.points.reserve(chain.size());
    for (int i : chain) trace.points.push_back({result.grid.ers[i].x(), result.grid.ers[i].y()});
    add_colour(image, result.grid, chain, trace);
    result.traces.push_back(std::move(trace));
  }
  return result;
}

}  // namespace shape
}  // namespace host

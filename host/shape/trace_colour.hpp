// Colour added to GVG's traces (thesis 11.1: "the color information is
// additionally used to recognize different objects"): each ER's two sides
// sampled a few pixels along and against its gradient, a majority vote a
// trace, then the kind from the pair: white against green is a field line,
// a goal's colour (or white against anything but green, along a mostly
// vertical edge) a goal post, orange the ball.
#pragma once
#include "host/shape/gvg.hpp"

namespace host {
namespace shape {

// Fills bright_side, dark_side, kind, and for lines centre and width_px.
void add_colour(const RgbImage& image, const CellGrid& grid, const ErChain& chain, EdgeTrace& trace);

}  // namespace shape
}  // namespace host

// shape_run --overlay: the results drawn on a copy of the image (thesis
// fig. 11.8b and 11.14): each trace as a polyline in its kind's colour
// (lines red, goals yellow, ball magenta, others cyan) with its ERs as
// dots, line centres blue; ball candidates as their window and circle.
#pragma once
#include "host/shape/ball_search.hpp"
#include "host/shape/gvg.hpp"
#include "host/shape/image.hpp"

namespace host {
namespace shape {

void draw_traces(RgbImage& image, const GvgResult& result);
void draw_balls(RgbImage& image, const BallResult& result);

}  // namespace shape
}  // namespace host

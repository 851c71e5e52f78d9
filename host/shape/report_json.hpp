// The JSON shape_run prints: GVG's traces or the ball candidates, with the
// figures the thesis reports (scan counts; the number of recursive calls).
#pragma once
#include <string>
#include "host/shape/ball_search.hpp"
#include "host/shape/gvg.hpp"

namespace host {
namespace shape {

std::string gvg_json(const std::string& image, int width, int height, const GvgResult& result);
std::string ball_json(const std::string& image, int width, int height, const BallResult& result);

}  // namespace shape
}  // namespace host

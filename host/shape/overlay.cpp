#include "host/shape/overlay.hpp"

#include <algorithm>
#include <cmath>

namespace host {
namespace shape {
namespace {

struct Pen {
  uint8_t r, g, b;
};

void plot(RgbImage& im, int x, int y, Pen c) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  uint8_t* p = im.pixel(x, y);
  p[0] = c.r, p[1] = c.g, p[2] = c.b;
}

void line(RgbImage& im, double x0, double y0, double x1, double y1, Pen c) {
  int n = static_cast<int>(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
  for (int i = 0; i <= n; ++i) {
    double t = static_cast<double>(i) / n;
    plot(im, static_cast<int>(std::lround(x0 + t * (x1 - x0))), static_cast<int>(std::lround(y0 + t * (y1 - y0))), c);
  }
}

void dot(RgbImage& im, double x, double y, Pen c) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) plot(im, static_cast<int>(std::lround(x)) + dx, static_cast<int>(std::lround(y)) + dy, c);
}

Pen pen_of(TraceKind k) {
  switch (k) {
    case TraceKind::kLine: return {255, 0, 0};
    case TraceKind::kGoal: return {255, 230, 0};
    case TraceKind::kBall: return {255, 0, 255};
    default: return {0, 230, 230};
  }
}

}  // namespace

void draw_traces(RgbImage& im, const GvgResult& r) {
  for (const EdgeTrace& t : r.traces) {
    const Pen pen = pen_of(t.kind);
    for (size_t i = 0; i + 1 < t.points.size(); ++i)
      line(im, t.points[i].x, t.points[i].y, t.points[i + 1].x, t.points[i + 1].y, pen);
    for (const Point2& p : t.points) dot(im, p.x, p.y, pen);
    for (size_t i = 0; i + 1 < t.centre.size(); ++i)
      line(im, t.centre[i].x, t.centre[i].y, t.centre[i + 1].x, t.centre[i + 1].y, Pen{0, 0, 255});
  }
}

void draw_balls(RgbImage& im, const BallResult& r) {
  for (const BallCandidate& c : r.candidates) {
    const Pen box{255, 0, 255}, circle{255, 0, 0};
    line(im, c.x, c.y, c.x + c.size - 1, c.y, box);
    line(im, c.x, c.y + c.size - 1, c.x + c.size - 1, c.y + c.size - 1, box);
    line(im, c.x, c.y, c.x, c.y + c.size - 1, box);
    line(im, c.x + c.size - 1, c.y, c.x + c.size - 1, c.y + c.size - 1, box);
    for (int a = 0; a < 360; a += 2) {
      double t = a * 3.14159265358979323846 / 180;
      plot(im, static_cast<int>(std::lround(c.centre_x + c.radius * std::cos(t))),
           static_cast<int>(std::lround(c.centre_y + c.radius * std::sin(t))), circle);
    }
  }
}

}  // namespace shape
}  // namespace host

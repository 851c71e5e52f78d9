#include "host/shape/report_json.hpp"

#include <cstdio>

namespace host {
namespace shape {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string points(const std::vector<Point2>& ps) {
  std::string out = "[";
  for (size_t i = 0; i < ps.size(); ++i) out += (i ? ", [" : "[") + number(ps[i].x) + ", " + number(ps[i].y) + "]";
  return out + "]";
}

std::string header(const char* algo, const std::string& image, int width, int height) {
  return std::string("{\"algo\": \"") + algo + "\", \"image\": " + quoted(image) + ", \"width\": " +
         std::to_string(width) + ", \"height\": " + std::to_string(height);
}

}  // namespace

std::string gvg_json(const std::string& image, int width, int height, const GvgResult& r) {
  int ers = 0, connections = 0;
  for (size_t i = 0; i < r.graph.valid.size(); ++i) ers += r.graph.valid[i], connections += r.graph.outbound[i] >= 0;
  std::string out = header("gvg", image, width, height);
  out += ", \"grid\": [" + std::to_string(r.grid.cols) + ", " + std::to_string(r.grid.rows) + "]";
  out += ", \"rows_scanned\": " + std::to_string(r.grid.stats.rows_scanned);
  out += ", \"pixels_scanned\": " + std::to_string(r.grid.stats.pixels_scanned);
  out += ", \"edge_pixels\": " + std::to_string(r.grid.stats.edge_pixels);
  out += ", \"edge_representers\": " + std::to_string(ers) + ", \"connections\": " + std::to_string(connections);
  out += ", \"traces\": [";
  for (size_t i = 0; i < r.traces.size(); ++i) {
    const EdgeTrace& t = r.traces[i];
    out += std::string(i ? "," : "") + "\n  {\"kind\": \"" + trace_kind_name(t.kind) + "\", \"bright\": \"" +
           colour_name(t.bright_side) + "\", \"dark\": \"" + colour_name(t.dark_side) + "\", \"points\": " +
           points(t.points);
    if (t.kind == TraceKind::kLine) out += ", \"width_px\": " + number(t.width_px) + ", \"centre\": " + points(t.centre);
    out += "}";
  }
  return out + "\n]}\n";
}

std::string ball_json(const std::string& image, int width, int height, const BallResult& r) {
  std::string out = header("ball", image, width, height);
  out += ", \"calls\": " + std::to_string(r.calls) + ", \"windows_evaluated\": " + std::to_string(r.windows_evaluated);
  out += ", \"edge_pixels\": " + std::to_string(r.edge_pixels) + ", \"raw_candidates\": " + std::to_string(r.raw_candidates);
  out += ", \"candidates\": [";
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    const BallCandidate& c = r.candidates[i];
    out += std::string(i ? "," : "") + "\n  {\"centre\": [" + number(c.centre_x) + ", " + number(c.centre_y) +
           "], \"radius\": " + number(c.radius) + ", \"window\": [" + std::to_string(c.x) + ", " +
           std::to_string(c.y) + ", " + std::to_string(c.size) + "], \"level\": " + std::to_string(c.level) +
           ", \"edge_pixels\": " + std::to_string(c.edge_pixels) + ", \"uniformity\": " + number(c.uniformity * 100) +
           "e-2, \"radial\": " + number(c.radial * 100) + "e-2}";
  }
  return out + "\n]}\n";
}

}  // namespace shape
}  // namespace host

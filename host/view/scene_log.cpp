#include "host/view/scene_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace host {
namespace view {

namespace {
const char* const kMagic = "# fumanoid scene log 1";
const char* const kSuffix[7] = {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"};
}  // namespace

BodyPose body_pose_of(const world::Pose& pose) {
  BodyPose b;
  for (int i = 0; i < 3; ++i) b.position[i] = pose.position[i];
  // Shepperd's method: from the largest of the four squares, for accuracy.
  const double* m = pose.rotation;
  double tr = m[0] + m[4] + m[8];
  double w, x, y, z;
  if (tr > 0) {
    double s = std::sqrt(tr + 1.0) * 2;
    w = 0.25 * s, x = (m[7] - m[5]) / s, y = (m[2] - m[6]) / s, z = (m[3] - m[1]) / s;
  } else if (m[0] > m[4] && m[0] > m[8]) {
    double s = std::sqrt(1.0 + m[0] - m[4] - m[8]) * 2;
    w = (m[7] - m[5]) / s, x = 0.25 * s, y = (m[1] + m[3]) / s, z = (m[2] + m[6]) / s;
  } else if (m[4] > m[8]) {
    double s = std::sqrt(1.0 + m[4] - m[0] - m[8]) * 2;
    w = (m[2] - m[6]) / s, x = (m[1] + m[3]) / s, y = 0.25 * s, z = (m[5] + m[7]) / s;
  } else {
    double s = std::sqrt(1.0 + m[8] - m[0] - m[4]) * 2;
    w = (m[3] - m[1]) / s, x = (m[2] + m[6]) / s, y = (m[5] + m[7]) / s, z = 0.25 * s;
  }
  double n = std::sqrt(w * w + x * x + y * y + z * z);
  b.q[0] = w / n, b.q[1] = x / n, b.q[2] = y / n, b.q[3] = z / n;
  return b;
}

void rotation_of(const double q[4], double r[9]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  r[0] = 1 - 2 * (y * y + z * z), r[1] = 2 * (x * y - w * z), r[2] = 2 * (x * z + w * y);
  r[3] = 2 * (x * y + w * z), r[4] = 1 - 2 * (x * x + z * z), r[5] = 2 * (y * z - w * x);
  r[6] = 2 * (x * z - w * y), r[7] = 2 * (y * z + w * x), r[8] = 1 - 2 * (x * x + y * y);
}

SceneLogWriter::~SceneLogWriter() { close(); }

bool SceneLogWriter::open(const std::string& path, const world::RobotModel& model, std::string& error) {
  close();
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) {
    error = "--scene " + path + ": " + std::strerror(errno);
    return false;
  }
  std::fprintf(file_, "%s\n# robot %s\ntime_s,ball_x,ball_y,ball_z", kMagic, model.name.c_str());
  for (const world::BodySpec& b : model.bodies)
    for (const char* s : kSuffix) std::fprintf(file_, ",%s%s", b.name.c_str(), s);
  std::fprintf(file_, "\n");
  return true;
}

void SceneLogWriter::write(double t, const world::Robot& robot, const double ball[3]) {
  if (!file_) return;
  std::fprintf(file_, "%.3f,%.5f,%.5f,%.5f", t, ball[0], ball[1], ball[2]);
  for (std::size_t i = 0; i < robot.model().bodies.size(); ++i) {
    BodyPose b = body_pose_of(robot.body_pose(i));
    std::fprintf(file_, ",%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", b.position[0], b.position[1], b.position[2], b.q[0],
                 b.q[1], b.q[2], b.q[3]);
  }
  std::fprintf(file_, "\n");
}

void SceneLogWriter::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

bool read_scene_log(const std::string& path, SceneLog& out, std::string& error) {
  out = SceneLog{};
  std::ifstream in(path);
  if (!in) {
    error = path + ": " + std::strerror(errno);
    return false;
  }
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    error = path + ":" + std::to_string(line_no) + ": " + why;
    return false;
  };
  std::string line;
  if (!std::getline(in, line) || (++line_no, line != kMagic)) return fail("not a scene log (no '" + std::string(kMagic) + "')");
  if (!std::getline(in, line) || (++line_no, line.rfind("# robot ", 0) != 0)) return fail("no '# robot NAME' line");
  out.robot = line.substr(8);
  if (!std::getline(in, line)) return fail("no header");
  ++line_no;
  std::vector<std::string> names;
  {
    std::stringstream s(line);
    std::string name;
    while (std::getline(s, name, ',')) names.push_back(name);
  }
  if (names.size() < 4 || (names.size() - 4) % 7 != 0 || names[0] != "time_s")
    return fail("a header of time_s, ball_x/y/z and 7 columns a body");
  for (std::size_t i = 4; i < names.size(); i += 7) {
    const std::string& n = names[i];
    if (n.size() < 3 || n.compare(n.size() - 2, 2, "_x") != 0) return fail("column '" + n + "' is not a body's _x");
    out.bodies.push_back(n.substr(0, n.size() - 2));
  }
  const std::size_t columns = names.size();
  double last_t = -1e300;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<double> v;
    const char* p = line.c_str();
    for (;;) {
      char* end = nullptr;
      errno = 0;
      double x = std::strtod(p, &end);
      if (end == p || errno == ERANGE || !std::isfinite(x)) return fail("column " + std::to_string(v.size() + 1) + ": not a number");
      v.push_back(x);
      if (*end == '\0') break;
      if (*end != ',') return fail("column " + std::to_string(v.size()) + ": junk after the number");
      p = end + 1;
    }
    if (v.size() != columns)
      return fail(std::to_string(v.size()) + " columns, the header has " + std::to_string(columns));
    if (v[0] < last_t) return fail("time goes backwards");
    last_t = v[0];
    SceneFrame f;
    f.t = v[0];
    for (int i = 0; i < 3; ++i) f.ball[i] = v[1 + i];
    for (std::size_t b = 0; b < out.bodies.size(); ++b) {
      BodyPose pose;
      const double* c = &v[4 + 7 * b];
      for (int i = 0; i < 3; ++i) pose.position[i] = c[i];
      double n = std::sqrt(c[3] * c[3] + c[4] * c[4] + c[5] * c[5] + c[6] * c[6]);
      if (n < 0.5 || n > 1.5) return fail("body " + out.bodies[b] + ": not a unit quaternion");
      for (int i = 0; i < 4; ++i) pose.q[i] = c[3 + i] / n;
      f.bodies.push_back(pose);
    }
    out.frames.push_back(f);
  }
  if (out.frames.empty()) return fail("no frames");
  return true;
}

const SceneFrame* frame_at(const SceneLog& log, double t) {
  if (log.frames.empty()) return nullptr;
  const SceneFrame* best = &log.frames.front();
  for (const SceneFrame& f : log.frames) {
    if (f.t > t) break;
    best = &f;
  }
  return best;
}

}  // namespace view
}  // namespace host

#include "host/view/render_scene.hpp"

#include <cmath>
#include "host/vision/frame_regions.hpp"
#include "host/world/robot_camera.hpp"
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace view {

namespace {
constexpr double kPi = 3.14159265358979323846;
const double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

Colour of(world::Rgb c) { return Colour{c.r, c.g, c.b}; }

world::Pose pose_of(const BodyPose& b) {
  world::Pose p;
  for (int i = 0; i < 3; ++i) p.position[i] = b.position[i];
  rotation_of(b.q, p.rotation);
  return p;
}

// A white line of the carpet as a thin quad just above it.
void line_quad(Raster& r, double x0, double y0, double x1, double y1, double width) {
  double dx = x1 - x0, dy = y1 - y0, n = std::hypot(dx, dy);
  if (n <= 0) return;
  double nx = -dy / n * width / 2, ny = dx / n * width / 2;
  const double xy[8] = {x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny};
  r.ground_quad(xy, 0.002, line_colour());
}

void draw_field(Raster& r, const world::FieldGeometry& g) {
  double hx = g.length / 2 + g.carpet_margin, hy = g.width / 2 + g.carpet_margin;
  const double carpet[8] = {-hx, -hy, hx, -hy, hx, hy, -hx, hy};
  r.ground_quad(carpet, 0.0, carpet_colour());
  for (const world::LineSegment& s : g.lines()) line_quad(r, s.x0, s.y0, s.x1, s.y1, g.line_width);
  constexpr int kArcs = 48;
  double cr = g.centre_circle_diameter / 2;
  for (int i = 0; i < kArcs; ++i) {
    double a0 = 2 * kPi * i / kArcs, a1 = 2 * kPi * (i + 1) / kArcs;
    line_quad(r, cr * std::cos(a0), cr * std::sin(a0), cr * std::cos(a1), cr * std::sin(a1), g.line_width);
  }
  for (const world::FieldGeometry::Box& b : g.goal_boxes()) r.box(b.centre, kIdentity, b.size, goal_colour(b.yellow));
  // The poles (field_raycast.hpp's colours): three segments, drawn square.
  for (double s : {1.0, -1.0}) {
    double y = s * (g.width / 2 + g.pole_offset), h = g.pole_height / 3;
    for (int k = 0; k < 3; ++k) {
      bool yellow = (k == 1) != (s > 0);
      double c[3] = {0, y, h * (k + 0.5)}, size[3] = {g.pole_diameter, g.pole_diameter, h};
      r.box(c, kIdentity, size, goal_colour(yellow));
    }
  }
}
}  // namespace

Colour carpet_colour() { return of(world::nominal_rgb(vision_fw::kGreen)); }
Colour line_colour() { return of(world::nominal_rgb(vision_fw::kWhite)); }
Colour ball_colour() { return of(world::nominal_rgb(vision_fw::kOrange)); }
Colour goal_colour(bool yellow) { return of(world::nominal_rgb(yellow ? vision_fw::kYellow : vision_fw::kBlue)); }
Colour region_box_colour() { return Colour{255, 0, 255}; }

Colour body_colour(const world::BodySpec& body, int index) {
  if (index == 0) return Colour{70, 70, 80};  // the trunk
  if (body.name.find("foot") != std::string::npos) return Colour{40, 40, 40};
  return Colour{190, 190, 200};
}

Image robot_camera_image(const world::RobotModel& model, const SceneFrame& frame, const world::FieldGeometry& field,
                         world::Lens lens, size_t* region_count) {
  world::CameraScene scene;
  scene.geometry = field;
  for (int i = 0; i < 3; ++i) scene.ball[i] = frame.ball[i];
  world::CameraIntrinsics k = lens == world::Lens::kFisheye ? world::fisheye_camera() : world::pinhole_camera();
  int head = model.head >= 0 && static_cast<size_t>(model.head) < frame.bodies.size() ? model.head : 0;
  world::CameraPose pose = world::camera_pose_of(pose_of(frame.bodies[head]), world::camera_offset_in_head(model));
  world::CameraFrame f = world::render(k, pose, scene);
  Image image(f.width, f.height, Colour{});
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) image.at(u, v) = of(world::nominal_rgb(f.class_at(u, v)));
  auto regions = vision::frame_regions(f, vision_fw::kDefaultLut, 4);
  for (const vision_fw::RegionResult& reg : regions)
    if (reg.object != vision_fw::kGreen)
      draw_rectangle(image, reg.x_min, reg.y_min, reg.x_max, reg.y_max, region_box_colour());
  if (region_count) *region_count = regions.size();
  return image;
}

Image render_frame(const world::RobotModel& model, const SceneFrame& frame, const world::FieldGeometry& field,
                   const ViewOptions& o) {
  ViewCamera camera = o.camera;
  if (o.follow_robot && !frame.bodies.empty()) {
    for (int i = 0; i < 3; ++i) {
      double offset = camera.eye[i] - camera.target[i];
      camera.target[i] = frame.bodies[0].position[i] * (i < 2 ? 1.0 : 0.0) + (i == 2 ? camera.target[2] : 0.0);
      camera.eye[i] = camera.target[i] + offset;
    }
  }
  Raster r(o.width, o.height, camera, Colour{150, 160, 175});
  draw_field(r, field);
  r.sphere(frame.ball, field.ball_diameter / 2, ball_colour());
  for (size_t i = 0; i < model.bodies.size() && i < frame.bodies.size(); ++i) {
    double rotation[9];
    rotation_of(frame.bodies[i].q, rotation);
    const world::Vec3& s = model.bodies[i].size;
    double size[3] = {s.x, s.y, s.z};
    r.box(frame.bodies[i].position, rotation, size, body_colour(model.bodies[i], static_cast<int>(i)));
  }
  Image out = r.image();
  if (o.camera_inset) {
    Image inset = robot_camera_image(model, frame, field, o.lens);
    int scale = out.width >= 960 ? 2 : 1;
    int x = out.width - scale * inset.width - 10, y = 10;
    blit_scaled(out, inset, x, y, scale);
    draw_rectangle(out, x - 1, y - 1, x + scale * inset.width, y + scale * inset.height, Colour{0, 0, 0});
  }
  return out;
}

}  // namespace view
}  // namespace host

#include "robot_model.hpp"

namespace host {
namespace world {

using models::ServoKind;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const Vec3 kRollAxis{1, 0, 0}, kPitchAxis{0, 1, 0}, kYawAxis{0, 0, 1};

// Servo masses, tables 2.1-2.3.
constexpr double kAx12Kg = 0.055, kRx28Kg = 0.072, kRx64Kg = 0.125;

int add(RobotModel& m, BodySpec b) {
  m.bodies.push_back(b);
  return static_cast<int>(m.bodies.size()) - 1;
}

BodySpec body(const std::string& name, int parent, Vec3 centre, Vec3 size, double mass, Vec3 anchor, Vec3 axis,
              uint8_t id, ServoKind kind, double min_deg = -150, double max_deg = 150) {
  BodySpec b;
  b.name = name;
  b.parent = parent;
  b.centre = centre;
  b.size = size;
  b.mass_kg = mass;
  b.anchor = anchor;
  b.axis = axis;
  b.servo_id = id;
  b.kind = kind;
  b.min_rad = min_deg * kDeg;
  b.max_rad = max_deg * kDeg;
  return b;
}

// A leg's dimensions, heights from the sole.
struct Leg {
  double y;                 // lateral position of the leg's axes
  double hip_yaw_z;         // hip yaw axis meets the trunk
  double hip_z;             // hip roll and pitch axes (intersecting)
  double knee_z[2];         // upper, lower knee (the lower one unused with one knee)
  bool double_knee;
  double ankle_z;           // ankle pitch and roll axes (intersecting)
  double foot_x, foot_y;    // sole size
  double foot_offset_x;     // sole centre ahead of the ankle
  double sphere_radius;
  double link_width;        // thigh and shank boxes
  ServoKind kind;
  double servo_kg;
  double frame_kg[7];       // hip yaw link, hip roll link, thigh, knee link, shank, ankle link, foot
  uint8_t first_id;
  const char* side;
};

void add_leg(RobotModel& m, const Leg& l, FootSpec& foot) {
  const double w = l.link_width, y = l.y, s = l.servo_kg;
  std::string p = std::string(l.side) + "_";
  uint8_t id = l.first_id;
  // Each body carries the servo whose case is bolted to it; its horn drives
  // the next body down.
  int yaw = add(m, body(p + "hip_yaw", 0, {0, y, (l.hip_yaw_z + l.hip_z) / 2}, {w, w, l.hip_yaw_z - l.hip_z},
                        l.frame_kg[0] + s, {0, y, l.hip_yaw_z}, kYawAxis, id++, l.kind, -90, 90));
  int roll = add(m, body(p + "hip_roll", yaw, {0, y, l.hip_z}, {w, w, w}, l.frame_kg[1] + s, {0, y, l.hip_z},
                         kRollAxis, id++, l.kind, -60, 60));
  double thigh_bottom = l.knee_z[0];
  int thigh = add(m, body(p + "thigh", roll, {0, y, (l.hip_z + thigh_bottom) / 2}, {w, w, l.hip_z - thigh_bottom},
                          l.frame_kg[2] + s, {0, y, l.hip_z}, kPitchAxis, id++, l.kind, -120, 60));
  int above_shank = thigh;
  double shank_top = l.knee_z[0];
  if (l.double_knee) {
    // The knee link between the two knee servos (thesis 2.3.4).
    above_shank = add(m, body(p + "knee_link", thigh, {0, y, (l.knee_z[0] + l.knee_z[1]) / 2},
                              {w, w, l.knee_z[0] - l.knee_z[1]}, l.frame_kg[3] + s, {0, y, l.knee_z[0]}, kPitchAxis,
                              id++, l.kind, -5, 130));
    shank_top = l.knee_z[1];
  }
  int shank = add(m, body(p + "shank", above_shank, {0, y, (shank_top + l.ankle_z) / 2}, {w, w, shank_top - l.ankle_z},
                          l.frame_kg[4] + s, {0, y, shank_top}, kPitchAxis, id++, l.kind, -5, 130));
  int ankle = add(m, body(p + "ankle", shank, {0, y, l.ankle_z}, {w * 0.8, w * 0.8, w * 0.8}, l.frame_kg[5] + s,
                          {0, y, l.ankle_z}, kPitchAxis, id++, l.kind, -90, 90));
  double plate = 2 * l.sphere_radius;  // the plate's underside rests on the spheres' tops
  int f = add(m, body(p + "foot", ankle, {l.foot_offset_x, y, plate + 0.005}, {l.foot_x, l.foot_y, 0.01},
                      l.frame_kg[6], {0, y, l.ankle_z}, kRollAxis, id++, l.kind, -60, 60));
  foot.body = f;
  foot.sphere_radius = l.sphere_radius;
  double fx = l.foot_x / 2 - l.sphere_radius, fy = l.foot_y / 2 - l.sphere_radius, r = l.sphere_radius;
  double cx = l.foot_offset_x;
  foot.corners[0] = {cx + fx, y + fy, r};
  foot.corners[1] = {cx + fx, y - fy, r};
  foot.corners[2] = {cx - fx, y + fy, r};
  foot.corners[3] = {cx - fx, y - fy, r};
}

struct Arm {
  double y;           // shoulder pitch axis at the trunk's side
  double z;
  double upper_len, fore_len;  // fore_len 0: no elbow
  ServoKind kind;
  double servo_kg;
  double frame_kg[3];  // shoulder link, upper arm, forearm
  uint8_t first_id;
  const char* side;
};

void add_arm(RobotModel& m, const Arm& a) {
  std::string p = std::string(a.side) + "_";
  double out = a.y > 0 ? 1.0 : -1.0, w = 0.03, y = a.y + out * 0.02;
  uint8_t id = a.first_id;
  int shoulder = add(m, body(p + "shoulder", 0, {0, y, a.z}, {w, w, w}, a.frame_kg[0] + a.servo_kg, {0, a.y, a.z},
                             kPitchAxis, id++, a.kind));
  bool elbow = a.fore_len > 0;
  int upper = add(m, body(p + "upper_arm", shoulder, {0, y, a.z - a.upper_len / 2}, {w, w, a.upper_len},
                          a.frame_kg[1] + (elbow ? a.servo_kg : 0.0), {0, y, a.z}, kRollAxis, id++, a.kind, -90, 90));
  if (elbow)
    add(m, body(p + "forearm", upper, {0, y, a.z - a.upper_len - a.fore_len / 2}, {w, w, a.fore_len}, a.frame_kg[2],
                {0, y, a.z - a.upper_len}, kPitchAxis, id++, a.kind, -130, 10));
}

// A pair of mirrored limbs: the right one at -half_width (the robot's
// right, -y), the left at +half_width, each with its first servo ID. The
// right leg is the model's foot 1, the left foot 0.
void add_legs(RobotModel& m, Leg leg, double half_width, uint8_t right_first_id, uint8_t left_first_id) {
  Leg right = leg, left = leg;
  right.y = -half_width, right.first_id = right_first_id, right.side = "right";
  left.y = half_width, left.first_id = left_first_id, left.side = "left";
  add_leg(m, right, m.feet[1]);
  add_leg(m, left, m.feet[0]);
}
void add_arms(RobotModel& m, Arm arm, double half_width, uint8_t right_first_id, uint8_t left_first_id) {
  Arm right = arm, left = arm;
  right.y = -half_width, right.first_id = right_first_id, right.side = "right";
  left.y = half_width, left.first_id = left_first_id, left.side = "left";
  add_arm(m, right);
  add_arm(m, left);
}

}  // namespace

int RobotModel::body_index(const std::string& n) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::joint_of_servo(uint8_t id) const {
  for (std::size_t i = 1; i < bodies.size(); ++i)
    if (bodies[i].servo_id == id) return static_cast<int>(i);
  return -1;
}

double RobotModel::total_mass() const {
  double sum = 0.0;
  for (const BodySpec& b : bodies) sum += b.mass_kg;
  return sum;
}

std::vector<uint8_t> RobotModel::servo_ids() const {
  std::vector<uint8_t> ids;
  for (std::size_t i = 1; i < bodies.size(); ++i) ids.push_back(bodies[i].servo_id);
  return ids;
}

// 60 cm, 4.4 kg (table 2.6). Leg lengths from table 6.1 (2010 robot, the
// same leg): sole to ankle 35 mm, shank 96, knee link 43, thigh 111, hips
// 130 mm apart. IDs: right leg 1-7, left leg 8-14 (hip yaw, hip roll, hip
// pitch, upper knee, lower knee, ankle pitch, ankle roll), right arm 15-17,
// left arm 18-20 (shoulder pitch, shoulder roll, elbow), neck pan 21, tilt 22.
RobotModel fumanoid2009() {
  RobotModel m;
  m.name = "fumanoid2009";
  // Trunk: battery (4 Li-Po cells), the IO boards, the frame and the servo
  // cases bolted to it (2 hip yaw RX-64, 2 shoulder and the neck pan RX-28):
  // what remains of 4.4 kg.
  m.bodies.push_back(body("trunk", -1, {0, 0, 0.405}, {0.10, 0.16, 0.19}, 0.0, {}, {}, 0, ServoKind::kRx64));
  Leg leg{};
  leg.hip_yaw_z = 0.31;
  leg.hip_z = 0.285;
  leg.knee_z[0] = 0.174;  // 285 - 111
  leg.knee_z[1] = 0.131;  // - 43
  leg.double_knee = true;
  leg.ankle_z = 0.035;    // 131 - 96
  leg.foot_x = 0.16;
  leg.foot_y = 0.10;
  leg.foot_offset_x = 0.01;
  leg.sphere_radius = 0.005;
  leg.link_width = 0.045;
  leg.kind = ServoKind::kRx64;
  leg.servo_kg = kRx64Kg;
  const double frames[7] = {0.02, 0.02, 0.06, 0.02, 0.06, 0.02, 0.10};
  for (int i = 0; i < 7; ++i) leg.frame_kg[i] = frames[i];
  add_legs(m, leg, 0.065, 1, 8);
  Arm arm{};
  arm.z = 0.47;
  arm.upper_len = 0.10;
  arm.fore_len = 0.10;
  arm.kind = ServoKind::kRx28;
  arm.servo_kg = kRx28Kg;
  arm.frame_kg[0] = 0.01;
  arm.frame_kg[1] = 0.03;
  arm.frame_kg[2] = 0.06;
  add_arms(m, arm, 0.09, 15, 18);
  int neck = add(m, body("neck", 0, {0, 0, 0.515}, {0.03, 0.03, 0.03}, 0.01 + kRx28Kg, {0, 0, 0.50}, kYawAxis, 21,
                         ServoKind::kRx28, -120, 120));
  // The head: CPU board, camera board and camera (thesis 2.3.4, 3.2.3).
  m.head = add(m, body("head", neck, {0.01, 0, 0.565}, {0.06, 0.08, 0.07}, 0.20, {0, 0, 0.53}, kPitchAxis, 22,
                       ServoKind::kRx28, -60, 80));
  m.camera = {0.04, 0, 0.57};
  m.imu = {0, 0, 0.38};
  m.bodies[0].mass_kg = 4.4 - m.total_mass();
  m.height_m = 0.60;
  return m;
}

// 37 cm (table 2.4, the 2007 "LOLA" with its pan/tilt head and vision
// module); the Bioloid kit's brackets: sole to ankle 25 mm, shank and thigh
// 75 mm, hips 90 mm apart (widened for the battery between them, thesis
// 2.3.2). About 1.7 kg: 18 AX-12 (1 kg), brackets, CM-5, Li-Po pack, the
// vision module. IDs: right leg 1-6, left 7-12 (hip yaw, roll, pitch, knee,
// ankle pitch, roll), right arm 13-14, left 15-16, neck pan 17, tilt 18.
RobotModel bioloid2007() {
  RobotModel m;
  m.name = "bioloid2007";
  m.bodies.push_back(body("trunk", -1, {0, 0, 0.25}, {0.06, 0.12, 0.11}, 0.0, {}, {}, 0, ServoKind::kAx12));
  Leg leg{};
  leg.hip_yaw_z = 0.195;
  leg.hip_z = 0.175;
  leg.knee_z[0] = 0.10;
  leg.knee_z[1] = 0.10;
  leg.double_knee = false;
  leg.ankle_z = 0.025;
  leg.foot_x = 0.10;
  leg.foot_y = 0.065;
  leg.foot_offset_x = 0.0;
  leg.sphere_radius = 0.004;
  leg.link_width = 0.035;
  leg.kind = ServoKind::kAx12;
  leg.servo_kg = kAx12Kg;
  const double frames[7] = {0.01, 0.01, 0.03, 0.0, 0.03, 0.01, 0.04};
  for (int i = 0; i < 7; ++i) leg.frame_kg[i] = frames[i];
  add_legs(m, leg, 0.045, 1, 7);
  Arm arm{};
  arm.z = 0.28;
  arm.upper_len = 0.13;
  arm.fore_len = 0.0;  // the elbow servos went to the neck (thesis 2.3.2)
  arm.kind = ServoKind::kAx12;
  arm.servo_kg = kAx12Kg;
  arm.frame_kg[0] = 0.01;
  arm.frame_kg[1] = 0.05;
  add_arms(m, arm, 0.075, 13, 15);
  int neck = add(m, body("neck", 0, {0, 0, 0.315}, {0.03, 0.03, 0.02}, 0.01 + kAx12Kg, {0, 0, 0.305}, kYawAxis, 17,
                         ServoKind::kAx12, -120, 120));
  m.head = add(m, body("head", neck, {0.01, 0, 0.35}, {0.05, 0.05, 0.04}, 0.08, {0, 0, 0.33}, kPitchAxis, 18,
                       ServoKind::kAx12, -60, 80));
  m.camera = {0.035, 0, 0.355};
  m.imu = {0, 0, 0.24};
  m.bodies[0].mass_kg = 1.7 - m.total_mass();
  m.height_m = 0.37;
  return m;
}

bool robot_model(const std::string& name, RobotModel& out) {
  if (name == "fumanoid2009") out = fumanoid2009();
  else if (name == "bioloid2007") out = bioloid2007();
  else return false;
  return true;
}

}  // namespace world
}  // namespace host

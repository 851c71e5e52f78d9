#include "robot.hpp"

#include <cmath>
#include <stdexcept>

namespace host {
namespace world {

namespace {

// World from model coordinates: turned by R = Rz(yaw) Ry(pitch) Rx(roll),
// then moved by (x, y, z).
struct Placement {
  double r[9];  // row-major
  double x, y, z;
  Placement(double x_, double y_, double yaw, double pitch, double roll) : x(x_), y(y_), z(0) {
    const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch),
                 cr = std::cos(roll), sr = std::sin(roll);
    const double m[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                         sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                         -sp,     cp * sr,                cp * cr};
    for (int i = 0; i < 9; ++i) r[i] = m[i];
  }
  void vector(const Vec3& v, double out[3]) const {
    for (int i = 0; i < 3; ++i) out[i] = r[3 * i] * v.x + r[3 * i + 1] * v.y + r[3 * i + 2] * v.z;
  }
  void point(const Vec3& v, double out[3]) const {
    vector(v, out);
    out[0] += x, out[1] += y, out[2] += z;
  }
};

// The lowest corner of the model's boxes so turned: what goes onto the carpet.
double lowest_z(const RobotModel& model, const Placement& at) {
  double low = 1e9;
  for (const BodySpec& b : model.bodies)
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner{b.centre.x + (k & 1 ? 0.5 : -0.5) * b.size.x, b.centre.y + (k & 2 ? 0.5 : -0.5) * b.size.y,
                        b.centre.z + (k & 4 ? 0.5 : -0.5) * b.size.z};
      double p[3];
      at.vector(corner, p);
      low = p[2] < low ? p[2] : low;
    }
  return low;
}

}  // namespace

Robot::Robot(Physics& physics, const RobotModel& model, double x, double y, double yaw, double pitch, double roll)
    : physics_(physics), model_(model) {
  Placement at(x, y, yaw, pitch, roll);
  if (pitch != 0.0 || roll != 0.0) at.z = 0.002 - lowest_z(model_, at);  // lying, just above the carpet
  dMatrix3 rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation[4 * i + j] = at.r[3 * i + j];
  for (int i = 0; i < 3; ++i) rotation[4 * i + 3] = 0;
  dWorldID world = physics_.world();
  const dSpaceID space = physics_.add_robot_space();
  for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
    const BodySpec& b = model_.bodies[i];
    dBodyID body = dBodyCreate(world);
    dMass mass;
    dMassSetBoxTotal(&mass, b.mass_kg, b.size.x, b.size.y, b.size.z);
    if (i > 0) {
      // The motor's rotor and gears, N^2 J_rotor at the output (dc_motor.hpp),
      // added to the driven body about the joint axis: an approximation (it
      // acts on the relative motion), docs/robot_models.md.
      double j = models::motor_params(b.kind).inertia_kg_m2;
      const double a[3] = {b.axis.x, b.axis.y, b.axis.z};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) mass.I[4 * r + c] += j * a[r] * a[c];
    }
    dBodySetMass(body, &mass);
    double p[3];
    at.point(b.centre, p);
    dBodySetPosition(body, p[0], p[1], p[2]);
    dBodySetRotation(body, rotation);
    // Every part can hit the ground (a robot that falls lands on its frame).
    dGeomID box = dCreateBox(space, b.size.x, b.size.y, b.size.z);
    dGeomSetBody(box, body);
    Physics::classify(box, kRobotGeoms);
    bodies_.push_back(body);
  }
  hinges_.assign(model_.bodies.size(), nullptr);
  for (std::size_t i = 1; i < model_.bodies.size(); ++i) {
    const BodySpec& b = model_.bodies[i];
    dJointID hinge = dJointCreateHinge(world, nullptr);
    // child first: the angle is the driven body's turn about the axis.
    dJointAttach(hinge, bodies_[i], bodies_[static_cast<std::size_t>(b.parent)]);
    double anchor[3], axis[3];
    at.point(b.anchor, anchor);
    at.vector(b.axis, axis);
    dJointSetHingeAnchor(hinge, anchor[0], anchor[1], anchor[2]);
    dJointSetHingeAxis(hinge, axis[0], axis[1], axis[2]);
    dJointSetHingeParam(hinge, dParamLoStop, b.min_rad);
    dJointSetHingeParam(hinge, dParamHiStop, b.max_rad);
    dJointSetHingeParam(hinge, dParamFudgeFactor, 0.0);  // no motor torque added at a stop
    hinges_[i] = hinge;
  }
  for (int f = 0; f < 2; ++f) {
    const FootSpec& foot = model_.feet[f];
    dBodyID body = bodies_[static_cast<std::size_t>(foot.body)];
    const BodySpec& spec = model_.bodies[static_cast<std::size_t>(foot.body)];
    for (int c = 0; c < 4; ++c) {
      dGeomID sphere = dCreateSphere(space, foot.sphere_radius);
      dGeomSetBody(sphere, body);
      const Vec3& v = foot.corners[c];
      dGeomSetOffsetPosition(sphere, v.x - spec.centre.x, v.y - spec.centre.y, v.z - spec.centre.z);
      Physics::classify(sphere, kRobotGeoms);
      foot_sensors_[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = physics_.add_sensor(sphere);
    }
  }
}

Robot::~Robot() = default;  // the bodies, joints and geoms go with the Physics

void Robot::attach_servo(mcu::host::Chip& chip, uint8_t id, models::ServoModelOptions options) {
  int body = model_.joint_of_servo(id);
  if (body < 0) throw std::invalid_argument("robot " + model_.name + " has no servo " + std::to_string(id));
  for (const Drive& d : drives_)
    if (d.body == static_cast<std::size_t>(body)) throw std::invalid_argument("servo " + std::to_string(id) + " attached twice");
  const BodySpec& b = model_.bodies[static_cast<std::size_t>(body)];
  options.limit_stops = false;  // the joint's stops are the hinge's
  options.initial_angle_rad = joint_angle(static_cast<std::size_t>(body));
  Drive d;
  d.body = static_cast<std::size_t>(body);
  d.hinge = hinges_[d.body];
  d.model = std::make_unique<models::ServoModel>(chip, b.kind, models::Load{}, options);
  d.model->watch_pwm();
  // The gear's Coulomb friction: an angular motor holding the relative
  // velocity at 0 with at most that torque (exact stick-slip, implicit).
  d.friction = dJointCreateAMotor(physics_.world(), nullptr);
  dJointAttach(d.friction, bodies_[d.body], bodies_[static_cast<std::size_t>(b.parent)]);
  dJointSetAMotorMode(d.friction, dAMotorUser);
  dJointSetAMotorNumAxes(d.friction, 1);
  dVector3 axis;
  dJointGetHingeAxis(d.hinge, axis);
  dJointSetAMotorAxis(d.friction, 0, 0, axis[0], axis[1], axis[2]);
  dJointSetAMotorParam(d.friction, dParamVel, 0.0);
  dJointSetAMotorParam(d.friction, dParamFMax, d.model->motor().params().coulomb_nm);
  drives_.push_back(std::move(d));
}

void Robot::attach_imu(mcu::host::Chip& chip, models::ImuOptions options) {
  imu_chip_ = &chip;
  imu_ = std::make_unique<models::ImuModel>(chip, options);
  imu_started_ = false;
  imu_step();  // the board reads gravity from its first sample
}

void Robot::attach_feet(mcu::host::Chip& chip) {
  feet_chip_ = &chip;
  feet_started_ = false;
  feet_step();
}

models::ServoModel* Robot::servo(uint8_t id) {
  for (Drive& d : drives_)
    if (model_.bodies[d.body].servo_id == id) return d.model.get();
  return nullptr;
}

void Robot::push(const double impulse[3]) {
  double h = physics_.step_size();
  // Two pushes in one step add up.
  for (int i = 0; i < 3; ++i) push_force_[i] = (pushing_ ? push_force_[i] : 0.0) + impulse[i] / h;
  pushing_ = true;
}

void Robot::before_step() {
  for (Drive& d : drives_) {
    // Eqs. 5.1-5.3 at the output: tau = K (V - K w) / R - b_v w, i.e. a
    // damping b and the speed w0 = (K V / R) / b at which the torque is 0.
    // ODE's motor row with CFM = 1/b gives exactly tau = b (w0 - w_new).
    models::Terminals t = d.model->terminals_now();
    const models::MotorParams& p = d.model->motor().params();
    double b = p.viscous_nm_s + (t.conducting ? p.k * p.k / p.resistance : 0.0);
    double w0 = t.conducting ? (p.k * t.volts / p.resistance) / b : 0.0;
    double peak = 3.0 * p.k * 18.0 / p.resistance;  // bounds the row; above any torque it can make
    dJointSetHingeParam(d.hinge, dParamVel, w0);
    dJointSetHingeParam(d.hinge, dParamFMax, peak);
    dJointSetHingeParam(d.hinge, dParamCFM, 1.0 / b);
  }
  if (pushing_) {
    dBodyAddForce(bodies_[0], push_force_[0], push_force_[1], push_force_[2]);
    pushing_ = false;
  }
}

void Robot::after_step() {
  double h = physics_.step_size();
  for (Drive& d : drives_) d.model->follow(h, dJointGetHingeAngle(d.hinge), dJointGetHingeAngleRate(d.hinge));
  if (imu_) imu_step();
  if (feet_chip_) feet_step();
}

void Robot::imu_step() {
  dBodyID trunk = bodies_[0];
  const BodySpec& t = model_.bodies[0];
  dVector3 v;
  dBodyGetRelPointVel(trunk, model_.imu.x - t.centre.x, model_.imu.y - t.centre.y, model_.imu.z - t.centre.z, v);
  double h = physics_.step_size();
  double f_world[3];
  for (int i = 0; i < 3; ++i) {
    double a = imu_started_ ? (v[i] - imu_velocity_[i]) / h : 0.0;
    f_world[i] = a + (i == 2 ? models::kGravity : 0.0);  // specific force: a - g
    imu_velocity_[i] = v[i];
  }
  imu_started_ = true;
  dVector3 f, w;
  dBodyVectorFromWorld(trunk, f_world[0], f_world[1], f_world[2], f);
  const dReal* wa = dBodyGetAngularVel(trunk);
  dBodyVectorFromWorld(trunk, wa[0], wa[1], wa[2], w);
  for (int i = 0; i < 3; ++i) {
    imu_force_[i] = f[i];
    imu_rate_[i] = w[i];
  }
  imu_->update(h, imu_force_, imu_rate_);
}

void Robot::feet_step() {
  uint8_t bits = foot_contact_bits();
  uint8_t changed = feet_started_ ? static_cast<uint8_t>(bits ^ feet_written_) : 0xFF;
  feet_written_ = bits;
  feet_started_ = true;
  for (uint8_t c = 0; c < 8; ++c) {
    if (!((changed >> c) & 1)) continue;
    // A button to ground: pressed reads low. Channels 0-5 on PC0-5, 6-7 on PD6-7.
    feet_chip_->set_input_pin(c < 6 ? 'C' : 'D', c, !((bits >> c) & 1));
  }
}

double Robot::joint_angle(std::size_t body) const { return dJointGetHingeAngle(hinges_[body]); }

Pose Robot::body_pose(std::size_t body) const {
  Pose p;
  const dReal* pos = dBodyGetPosition(bodies_[body]);
  const dReal* r = dBodyGetRotation(bodies_[body]);
  for (int i = 0; i < 3; ++i) p.position[i] = pos[i];
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 3; ++c) p.rotation[3 * row + c] = r[4 * row + c];
  return p;
}

void Robot::body_velocity(std::size_t body, const double at[3], double linear[3], double angular[3]) const {
  dVector3 v;
  dBodyGetPointVel(bodies_[body], at[0], at[1], at[2], v);
  const dReal* w = dBodyGetAngularVel(bodies_[body]);
  for (int i = 0; i < 3; ++i) {
    linear[i] = v[i];
    angular[i] = w[i];
  }
}

void Robot::centre_of_mass(double out[3]) const {
  double sum[3] = {0, 0, 0}, mass = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    double m = model_.bodies[i].mass_kg;
    for (int k = 0; k < 3; ++k) sum[k] += m * p[k];
    mass += m;
  }
  for (int k = 0; k < 3; ++k) out[k] = sum[k] / mass;
}

void Robot::trunk_tilt(double& pitch, double& roll) const {
  // The world's up in trunk axes: the third row of R (world from body).
  const dReal* r = dBodyGetRotation(bodies_[0]);
  double ux = r[8], uy = r[9], uz = r[10];
  pitch = std::atan2(-ux, uz);
  roll = std::atan2(uy, uz);
}

double Robot::trunk_tilt_from_vertical() const {
  const dReal* r = dBodyGetRotation(bodies_[0]);
  double uz = r[10];
  return std::acos(uz > 1.0 ? 1.0 : (uz < -1.0 ? -1.0 : uz));
}

bool Robot::foot_contact(int foot, int corner) const {
  return physics_.touched(foot_sensors_[static_cast<std::size_t>(foot)][static_cast<std::size_t>(corner)]);
}

uint8_t Robot::foot_contact_bits() const {
  uint8_t bits = 0;
  for (int f = 0; f < 2; ++f)
    for (int c = 0; c < 4; ++c)
      if (foot_contact(f, c)) bits = static_cast<uint8_t>(bits | (1u << (4 * f + c)));
  return bits;
}

}  // namespace world
}  // namespace host

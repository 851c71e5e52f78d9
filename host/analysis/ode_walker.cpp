#include "host/analysis/ode_walker.hpp"

#include <ode/ode.h>

#include <cmath>

namespace host {
namespace analysis {

namespace {

constexpr double kG = 9.81;
constexpr double kFootThickness = 0.01;
constexpr double kThighLength = 0.1;
constexpr double kContactStiffness = 2.0e4;  // N/m a contact point
constexpr double kContactDamping = 150.0;    // N s/m a contact point

// dInitODE2 once a process (as host/world/physics.cpp does for its worlds).
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};

double body_angle(dBodyID b) {  // rotation about z, counter-clockwise positive
  const dReal* r = dBodyGetRotation(b);
  return std::atan2(r[4], r[0]);
}

struct Leg {
  dBodyID thigh, shank, foot;
  dJointID knee;
  dGeomID sole;
  bool contact;
};

class Walker {
 public:
  // Both legs from the hip at `hip_y`, at angles psi (the foot-to-hip line
  // from the vertical, + when the hip is ahead of the foot).
  Walker(const OdeWalkerParameters& p, double stance_psi, double swing_psi) : p_(p) {
    static OdeLibrary library;
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, -kG, 0);
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-7);
    space_ = dSimpleSpaceCreate(nullptr);
    ground_ = dCreatePlane(space_, 0, 1, 0, 0);
    contacts_ = dJointGroupCreate(0);
    const double hip_y = p.leg_m * std::cos(stance_psi);
    pelvis_ = dBodyCreate(world_);
    dMass m;
    dMassSetSphereTotal(&m, p.hip_mass_kg, 0.02);
    dBodySetMass(pelvis_, &m);
    dBodySetPosition(pelvis_, 0, hip_y, 0);
    planar(pelvis_);
    build_leg(legs_[0], hip_y, stance_psi);
    build_leg(legs_[1], hip_y, swing_psi);
    // The hip: the inter-leg hinge, and the hip mass on it.
    hip_ = dJointCreateHinge(world_, nullptr);
    dJointAttach(hip_, legs_[0].thigh, legs_[1].thigh);
    dJointSetHingeAnchor(hip_, 0, hip_y, 0);
    dJointSetHingeAxis(hip_, 0, 0, 1);
    dJointID carry = dJointCreateHinge(world_, nullptr);
    dJointAttach(carry, pelvis_, legs_[0].thigh);
    dJointSetHingeAnchor(carry, 0, hip_y, 0);
    dJointSetHingeAxis(carry, 0, 0, 1);
  }
  ~Walker() {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
  }
  Walker(const Walker&) = delete;
  Walker& operator=(const Walker&) = delete;

  Leg& leg(int i) { return legs_[i]; }
  dBodyID pelvis() const { return pelvis_; }

  // Sets the walker rotating about leg `stance`'s foot with rate (psi dot).
  void rotate_about_foot(int stance, double rate) {
    const Point f = ankle_position(stance);
    const double fx = f.x, fy = f.y - kFootThickness;
    auto set = [&](dBodyID b, bool spin) {
      const dReal* pos = dBodyGetPosition(b);
      // psi grows clockwise: v = omega x r with omega = -rate z.
      dBodySetLinearVel(b, rate * (pos[1] - fy), -rate * (pos[0] - fx), 0);
      dBodySetAngularVel(b, 0, 0, spin ? -rate : 0);
    };
    set(pelvis_, false);
    for (Leg& l : legs_) {
      set(l.thigh, true);
      set(l.shank, true);
      set(l.foot, false);
    }
  }

  struct Point {
    double x, y;
  };
  Point ankle_position(int i) const {
    dVector3 a;
    dJointGetHingeAnchor(ankles_[i], a);
    return {a[0], a[1]};
  }
  double hip_x() const { return dBodyGetPosition(pelvis_)[0]; }
  double hip_y() const { return dBodyGetPosition(pelvis_)[1]; }
  // psi of leg i: the ankle-to-hip line from the vertical.
  double psi(int i) const {
    const Point a = ankle_position(i);
    return std::atan2(hip_x() - a.x, hip_y() - a.y);
  }
  double leg_rate(int i) const { return -dBodyGetAngularVel(legs_[i].thigh)[2]; }
  double thigh_psi(int i) const { return -body_angle(legs_[i].thigh); }

  double kinetic() const {
    double e = 0;
    for (dBodyID b : bodies()) {
      dMass m;
      dBodyGetMass(b, &m);
      const dReal* v = dBodyGetLinearVel(b);
      const dReal* w = dBodyGetAngularVel(b);
      e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1]) + 0.5 * m.I[10] * w[2] * w[2];
    }
    return e;
  }
  double energy() const {
    double e = kinetic();
    for (dBodyID b : bodies()) {
      dMass m;
      dBodyGetMass(b, &m);
      e += m.mass * kG * dBodyGetPosition(b)[1];
    }
    return e;
  }

  // The knee's slider to full length or fully shortened, at 0.5 m/s into
  // its stop, which then holds it: a locked knee does no work when the foot
  // lands (a servo still closing its last millimetre under the impact
  // would push energy in).
  void set_knee(int i, bool shortened) {
    dJointSetSliderParam(legs_[i].knee, dParamVel, shortened ? -0.5 : 0.5);
    dJointSetSliderParam(legs_[i].knee, dParamFMax, 300.0);  // twice a landing's peak force
  }
  // Equal and opposite torques about z.
  static void torque(dBodyID on, dBodyID reaction, double tz) {
    dBodyAddTorque(on, 0, 0, tz);
    dBodyAddTorque(reaction, 0, 0, -tz);
  }

  void step() {
    legs_[0].contact = legs_[1].contact = false;
    dSpaceCollide(space_, this, &Walker::near);
    dWorldStep(world_, p_.step_s);
    dJointGroupEmpty(contacts_);
  }

 private:
  void planar(dBodyID b) {
    dJointID j = dJointCreatePlane2D(world_, nullptr);
    dJointAttach(j, b, nullptr);
  }
  static void rod(dBodyID b, double mass, double length) {
    dMass m;
    dMassSetBoxTotal(&m, mass, 0.01, length, 0.01);
    dBodySetMass(b, &m);
  }
  void build_leg(Leg& leg, double hip_y, double psi) {
    const int index = &leg == &legs_[0] ? 0 : 1;
    const double ux = std::sin(psi), uy = std::cos(psi);  // foot -> hip
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, -psi);
    auto along = [&](double d, double& x, double& y) {  // d down the leg from the hip
      x = -d * ux;
      y = hip_y - d * uy;
    };
    double x, y;
    leg.thigh = dBodyCreate(world_);
    rod(leg.thigh, p_.thigh_mass_kg, kThighLength);
    along(kThighLength / 2, x, y);
    dBodySetPosition(leg.thigh, x, y, 0);
    dBodySetRotation(leg.thigh, r);
    const double ankle = p_.leg_m - kFootThickness, shank = ankle - kThighLength;
    leg.shank = dBodyCreate(world_);
    rod(leg.shank, p_.shank_mass_kg, shank);
    along(kThighLength + shank / 2, x, y);
    dBodySetPosition(leg.shank, x, y, 0);
    dBodySetRotation(leg.shank, r);
    // The foot plane, level, the ankle on its top d_b from the heel.
    double ax, ay;
    along(ankle, ax, ay);
    const double length = p_.foot_back_m + p_.foot_front_m;
    leg.foot = dBodyCreate(world_);
    dMass m;
    dMassSetBoxTotal(&m, p_.foot_mass_kg, length, kFootThickness, 0.03);
    dBodySetMass(leg.foot, &m);
    dBodySetPosition(leg.foot, ax + (p_.foot_front_m - p_.foot_back_m) / 2, ay - kFootThickness / 2, 0);
    leg.sole = dCreateBox(space_, length, kFootThickness, 0.03);
    dGeomSetBody(leg.sole, leg.foot);
    dGeomSetData(leg.sole, &leg);
    for (dBodyID b : {leg.thigh, leg.shank, leg.foot}) planar(b);
    leg.knee = dJointCreateSlider(world_, nullptr);
    dJointAttach(leg.knee, leg.thigh, leg.shank);
    dJointSetSliderAxis(leg.knee, ux, uy, 0);  // a negative position shortens the leg
    dJointSetSliderParam(leg.knee, dParamLoStop, -p_.clearance_m);
    dJointSetSliderParam(leg.knee, dParamHiStop, 0);
    ankles_[index] = dJointCreateHinge(world_, nullptr);
    dJointAttach(ankles_[index], leg.shank, leg.foot);
    dJointSetHingeAnchor(ankles_[index], ax, ay, 0);
    dJointSetHingeAxis(ankles_[index], 0, 0, 1);
    leg.contact = false;
  }
  std::vector<dBodyID> bodies() const {
    return {pelvis_, legs_[0].thigh, legs_[0].shank, legs_[0].foot, legs_[1].thigh, legs_[1].shank, legs_[1].foot};
  }
  static void near(void* data, dGeomID a, dGeomID b) {
    Walker* w = static_cast<Walker*>(data);
    if (a != w->ground_ && b != w->ground_) return;  // feet touch only the ground
    dGeomID sole = a == w->ground_ ? b : a;
    dContactGeom geoms[4];
    const int n = dCollide(sole, w->ground_, 4, geoms, sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      dContact c{};
      // A spring and damper per point, as host/world/physics.hpp's carpet
      // (2e4 N/m, 150 N s/m): ODE's ERP and CFM from them and the step.
      const double hk = w->p_.step_s * kContactStiffness;
      c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
      c.surface.mu = 1.0;
      c.surface.soft_erp = hk / (hk + kContactDamping);
      c.surface.soft_cfm = 1.0 / (hk + kContactDamping);
      c.geom = geoms[i];
      dJointID j = dJointCreateContact(w->world_, w->contacts_, &c);
      dJointAttach(j, dGeomGetBody(sole), nullptr);
    }
    if (n > 0) static_cast<Leg*>(dGeomGetData(sole))->contact = true;
  }

  OdeWalkerParameters p_;
  dWorldID world_;
  dSpaceID space_;
  dGeomID ground_;
  dJointGroupID contacts_;
  dBodyID pelvis_;
  dJointID hip_;
  Leg legs_[2];
  dJointID ankles_[2];
};

// The swing foot kept level, the swing leg to psi_target, both by PD on
// the absolute angles, torques against the neighbouring body.
void hold_swing(Walker& w, int swing, int stance, double psi_target) {
  Leg& s = w.leg(swing);
  const double foot_angle = body_angle(s.foot), foot_rate = dBodyGetAngularVel(s.foot)[2];
  Walker::torque(s.foot, s.shank, -0.05 * foot_angle - 0.001 * foot_rate);
  // psi grows clockwise (-z).
  const double error = psi_target - w.thigh_psi(swing);
  Walker::torque(s.thigh, w.leg(stance).thigh, -(8.0 * error - 0.25 * w.leg_rate(swing)));
}

}  // namespace

OdeWalkerRun run_ode_walker(const OdeWalkerParameters& p, double duration_s) {
  OdeWalkerRun run{false, false, 0, 0, {}, {}, {}, {}, {}, {}};
  Walker w(p, 0.0, 0.0);
  int stance = 0;
  w.rotate_about_foot(stance, p.start_speed_mps / p.leg_m);
  const double x0 = w.hip_x();
  bool airborne = false, extending = false;
  int pending = -1;  // strike index waiting for the old stance foot to leave
  double pending_since = 0, kinetic_last = w.kinetic(), next_sample = 0, stopped_since = -1;
  const int steps = static_cast<int>(duration_s / p.step_s);
  for (int n = 0; n < steps; ++n) {
    const double t = n * p.step_s;
    const int swing = 1 - stance;
    const double psi = w.psi(stance);
    // Swing: short, forward to -alpha/2; extend once it is there and the
    // hip is past the stance foot, so the leg is at full length, its knee
    // locked, when it lands.
    if (!extending && psi > 0.3 * p.opening_rad / 2 && w.thigh_psi(swing) < -p.opening_rad / 2 + 0.05) extending = true;
    w.set_knee(swing, !extending);
    w.set_knee(stance, false);
    hold_swing(w, swing, stance, -p.opening_rad / 2);
    // The stance ankle's torque (7.17): on the shank, + pushes the hip forward.
    Walker::torque(w.leg(stance).shank, w.leg(stance).foot, -p.ankle_torque_nm);
    w.step();
    if (!w.leg(swing).contact) airborne = true;
    if (pending >= 0 && t - pending_since >= 0.002) {  // the impact is over in a few steps
      run.strikes[pending].kinetic_after = w.kinetic();
      pending = -1;
    }
    if (airborne && extending && w.leg(swing).contact && w.psi(swing) < 0) {
      // Heel strike: the legs swap.
      OdeHeelStrike s{t, w.psi(stance) - w.psi(swing), kinetic_last, 0};
      run.strikes.push_back(s);
      pending = static_cast<int>(run.strikes.size()) - 1;
      pending_since = t;
      stance = swing;
      airborne = extending = false;
    }
    kinetic_last = w.kinetic();
    if (t >= next_sample) {
      run.time_s.push_back(t);
      run.hip_x.push_back(w.hip_x());
      run.hip_y.push_back(w.hip_y());
      run.energy_j.push_back(w.energy());
      run.stance_angle_rad.push_back(w.psi(stance));
      next_sample += 5e-3;
    }
    run.duration_s = t;
    if (w.hip_y() < 0.5 * p.leg_m) {
      run.fell = true;
      break;
    }
    // Stopped: the hip going backwards for 50 ms (it did not clear the
    // vertical over the stance foot).
    if (dBodyGetLinearVel(w.pelvis())[0] < 0) {
      if (stopped_since < 0) stopped_since = t;
      if (t - stopped_since > 0.05) {
        run.stopped = true;
        break;
      }
    } else {
      stopped_since = -1;
    }
  }
  if (pending >= 0) run.strikes.pop_back();
  run.walked_m = w.hip_x() - x0;
  return run;
}

AnkleWork ankle_torque_work(const OdeWalkerParameters& p, double from_rad, double to_rad, double start_rate) {
  // The swing leg held alpha ahead of the stance leg's, shortened, off the ground.
  Walker w(p, from_rad, from_rad - p.opening_rad);
  w.rotate_about_foot(0, start_rate);
  // Let the swing knee settle at its shortening before measuring.
  AnkleWork r{false, 0, 0, 0};
  double e0 = 0, psi0 = 0;
  bool measuring = false;
  for (int n = 0; n < static_cast<int>(3.0 / p.step_s); ++n) {
    w.set_knee(1, true);
    w.set_knee(0, false);
    hold_swing(w, 1, 0, w.thigh_psi(0) - p.opening_rad);
    if (measuring) Walker::torque(w.leg(0).shank, w.leg(0).foot, -p.ankle_torque_nm);
    w.step();
    const double psi = w.psi(0);
    if (measuring) r.largest_foot_tilt_rad = std::fmax(r.largest_foot_tilt_rad, std::fabs(body_angle(w.leg(0).foot)));
    if (!measuring && n * p.step_s > 0.02) {
      measuring = true;
      e0 = w.energy();
      psi0 = psi;
    }
    if (measuring && psi >= to_rad) {
      r.reached = true;
      r.energy_change_j = w.energy() - e0;
      r.torque_work_j = p.ankle_torque_nm * (psi - psi0);
      return r;
    }
    if (w.hip_y() < 0.5 * p.leg_m) break;
  }
  return r;
}

}  // namespace analysis
}  // namespace host

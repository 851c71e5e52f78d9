#include "walk_engine.hpp"

#include "kin_math.hpp"
#include "walk_probe.hpp"

namespace walk {

// No profiler: a test image links its own (walk_probe.hpp).
__attribute__((weak)) void walk_part_done(WalkPart) {}

namespace {

template <typename Real>
Real smooth(Real u) {  // 0 -> 1 with zero slope at both ends
  u = km::clamp(u, Real(0), Real(1));
  return u * u * (Real(3) - Real(2) * u);
}

template <typename Real>
Real toward(Real x, Real target, Real step) {
  if (x < target - step) return x + step;
  if (x > target + step) return x - step;
  return target;
}

template <typename Real>
Real mix(Real from, Real to, Real u) {
  return from + (to - from) * u;
}

// sin(pi u) for u in [0, 1], the pattern's bumps: cos(pi w) about the
// middle, w = u - 1/2, by its Taylor series to w^8 (within 2.5e-5; avr-libc's
// sinf reduces the range first and takes some 1,700 cycles, this 5
// multiplies).
template <typename Real>
Real sin_pi_unit(Real u) {
  const Real w = u - Real(0.5), w2 = w * w;
  const double p2 = km::kPi * km::kPi;
  return Real(1) + w2 * (Real(-p2 / 2) + w2 * (Real(p2 * p2 / 24) + w2 * (Real(-p2 * p2 * p2 / 720) + w2 * Real(p2 * p2 * p2 * p2 / 40320))));
}

// atan(x) for the step angles, |x| < 0.5 (A = atan(vx T / 2 l) at 0.6 m/s
// is 0.35): the odd series to x^11 (within 2e-5 at 0.5, against avr-libc's
// 2,840 cycles for atan2); past 0.5 the library's.
template <typename Real>
Real atan_small(Real x) {
  if (x > Real(0.5) || x < Real(-0.5)) return km::atan2(x, Real(1));
  const Real x2 = x * x;
  return x * (Real(1) + x2 * (Real(-1.0 / 3) + x2 * (Real(1.0 / 5) + x2 * (Real(-1.0 / 7) + x2 * (Real(1.0 / 9) + x2 * Real(-1.0 / 11))))));
}

inline Side other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
inline uint8_t index(Side s) { return s == Side::kLeft ? 0 : 1; }

}  // namespace

template <typename Real>
WalkEngine<Real>::WalkEngine(const WalkParameters<Real>& p)
    : p_(p), v_{0, 0, 0}, gate_(0), crouched_(0), waited_(0), last_corners_(0), tilt_{0, 0}, rate_{0, 0}, theta_rate_(0),
      ref_rate_(0), from_{}, last_{} {
  state_ = WalkState<Real>{};
  state_.stance = Side::kLeft;
  leg_length_ = pik_leg_length(p_.crouch, p_.geometry);
  const Real h = Real(0.01);
  length_slope_ = (pik_leg_length(p_.crouch + h, p_.geometry) - pik_leg_length(p_.crouch - h, p_.geometry)) / (2 * h);
  shortening_per_m_ = 1 / length_slope_;
  inverse_length_ = 1 / leg_length_;
  stance_kin_ = stance_kinematics(p_.crouch, p_.geometry);
  angle_for_[0] = angle_for_[1] = angle_for_[2] = -1;  // no speed yet: taken at the first step
  a_ = b_ = 0;
}

template <typename Real>
void WalkEngine<Real>::ramp_command(Real dt) {
  const Real vx = km::clamp(command_.vx, -p_.max_vx, p_.max_vx);
  const Real vy = km::clamp(command_.vy, -p_.max_vy, p_.max_vy);
  const Real vyaw = km::clamp(command_.vyaw, -p_.max_vyaw, p_.max_vyaw);
  const bool asked = vx != 0 || vy != 0 || vyaw != 0;
  const bool moving = v_[0] != 0 || v_[1] != 0 || v_[2] != 0;
  // Step in place first, move off once the stepping is established; come
  // to rest first, then let the stepping die out.
  const bool ready = crouched_ >= 1 && gate_ >= 1;
  v_[0] = toward(v_[0], ready ? vx : Real(0), p_.accel_x * dt);
  v_[1] = toward(v_[1], ready ? vy : Real(0), p_.accel_y * dt);
  v_[2] = toward(v_[2], ready ? vyaw : Real(0), p_.accel_yaw * dt);
  // (A division each only while the value moves.)
  if (crouched_ != 1) crouched_ = toward(crouched_, Real(1), dt / p_.crouch_time);
  const bool step = crouched_ >= 1 && (asked || moving);
  const Real gate_target = step ? Real(1) : Real(0);
  if (gate_ != gate_target) gate_ = toward(gate_, gate_target, dt / p_.start_time);
}

template <typename Real>
void WalkEngine<Real>::measure(const WalkInput<Real>& in) {
  if (in.imu_valid) {
    tilt_[0] = in.trunk_pitch;
    tilt_[1] = in.trunk_roll;
    rate_[0] = in.pitch_rate;
    rate_[1] = in.roll_rate;
  }
  if (!in.joints_valid) return;
  const bool upright = p_.stance_from_imu && in.imu_valid;
  for (uint8_t s = 0; s < 2; ++s) {
    const StanceAngles<Real> a = upright ? stance_angles_pik_upright(in.joints[s], in.trunk_pitch, in.trunk_roll, stance_kin_)
                                         : stance_angles_pik(in.joints[s], stance_kin_);
    sagittal_[s].add(a.sagittal, in.dt);
    frontal_[s].add(a.frontal, in.dt);
  }
  const uint8_t st = index(state_.stance);
  const Real per_interval = in.dt > 0 ? Real(1) / in.dt : Real(0);
  const Real ahead = in.joints_age * per_interval;  // in sample intervals
  theta_rate_ = sagittal_[st].extrapolate(1) - sagittal_[st].last;
  theta_rate_ *= per_interval;
  state_.theta_s = sagittal_[st].extrapolate(ahead);
  state_.beta = frontal_[st].extrapolate(ahead);
  frontal_limiter_.sample(state_.beta);
}

template <typename Real>
void WalkEngine<Real>::exchange_legs() {
  for (uint8_t s = 0; s < 2; ++s) from_[s] = last_[s];
  state_.stance = other(state_.stance);
  state_.phase = 0;
  waited_ = 0;
  last_corners_ = 0;
  ++state_.steps;
  if (state_.stance == Side::kLeft) frontal_limiter_.end_cycle(p_.frontal_smoothing);
}

template <typename Real>
void WalkEngine<Real>::phase_terms(PhaseTerms& t) {
  const Real phi = state_.phase, T = p_.step_period;
  t.s = smooth(phi);
  t.bump = sin_pi_unit(phi);
  const Real swing_u = km::clamp(phi / p_.swing_end, Real(0), Real(1));
  t.swing_s = smooth(swing_u);
  t.lift = sin_pi_unit(swing_u);
  t.ramp_in = smooth(phi * Real(1 / 0.15));
  // A = atan(vx T / 2 / l), b = atan(vy T / l): only when the speeds move.
  if (v_[0] != angle_for_[0] || v_[1] != angle_for_[1] || T != angle_for_[2]) {
    if (v_[0] != angle_for_[0] || T != angle_for_[2]) {
      a_ = atan_small(v_[0] * T * Real(0.5) * inverse_length_);
      ref_rate_ = 2 * a_ / T;
    }
    if (v_[1] != angle_for_[1] || T != angle_for_[2]) b_ = atan_small(v_[1] * T * inverse_length_);
    angle_for_[0] = v_[0];
    angle_for_[1] = v_[1];
    angle_for_[2] = T;
  }
  const Real c = v_[2] * T;
  // The lead step of a sideways step or a turn is the one whose swing leg
  // is on the side it goes to; the closing step brings both legs back.
  const bool swing_left = state_.stance == Side::kRight;
  t.roll_step = (swing_left == (b_ > 0)) ? b_ : Real(0);
  t.yaw_step = (swing_left == (c > 0)) ? c : Real(0);
  const Real crouched = crouched_ >= 1 ? Real(1) : smooth(crouched_);
  t.crouch = p_.crouch * crouched;
  t.lean = p_.torso_lean * crouched + p_.lean_per_vx * v_[0];
  t.shift = p_.sway * gate_ * (state_.stance == Side::kLeft ? Real(-1) : Real(1));
}

// The controllers' terms (fig. 7.7's Controller block) on the stance angle,
// for leg_pattern: the stance leg's ankle and length, the swing leg's
// landing and clearance.
template <typename Real>
void WalkEngine<Real>::control(PhaseTerms& t) {
  const Real a = a_, theta_s = state_.theta_s;
  state_.theta_ref = -a + 2 * a * state_.phase;
  const Real theta_ref = state_.theta_ref;
  const Real in = t.ramp_in * gate_;  // the stance terms ramp in over the step's first 15 %
  t.stance_foot_pitch = t.stance_foot_roll = t.stance_shortening = 0;
  if (p_.ankle_control) {
    state_.ankle_offset = -ankle_torque(p_.ankle_kp, theta_ref, theta_s) * in;
    t.stance_foot_pitch = state_.ankle_offset;
  }
  if (p_.stance_length_control) {
    const Real dl = stance_length_change(p_.stance_ke, p_.stance_ktheta, theta_s, theta_ref);
    state_.stance_change = dl;
    t.stance_shortening = dl * shortening_per_m_ * in;
  }
  t.side_step = 0;
  if (p_.gyro_damping) {
    // Falling forward (pitch rate +): the toes down push the body back;
    // falling right (roll rate +): the sole's right edge down pushes it left.
    t.stance_foot_pitch += p_.gyro_pitch * rate_[0] * in;
    t.stance_foot_roll = p_.gyro_roll * rate_[1] * in;
    // Rolling right (rate +) the swing foot lands further right (roll -).
    t.side_step = -p_.gyro_step * rate_[1];
  }
  Real outward = p_.gyro_step_max;  // the side away from the stance foot
  if (p_.capture_step && p_.capture_roll > 0) {
    const Real r = rate_[1], band = p_.capture_roll_band;
    if (r > band) t.side_step -= p_.capture_roll * (r - band);
    if (r < -band) t.side_step -= p_.capture_roll * (r + band);
    outward = p_.capture_roll_max;
  }
  // The left swing leg (right stance) goes out with roll +, the right one
  // with roll -.
  if (state_.stance == Side::kRight)
    t.side_step = km::clamp(t.side_step, -p_.gyro_step_max, outward) * gate_;
  else
    t.side_step = km::clamp(t.side_step, -outward, p_.gyro_step_max) * gate_;
  t.landing = -a;
  if (p_.step_length_control) t.landing = symmetric_swing_angle(p_.step_gain * gate_, -a, theta_s, theta_ref);
  if (p_.capture_step) {
    // The capture point's offset, (theta_s rate) / omega_0, as an angle:
    // running faster than the reference, the foot lands further forward.
    t.landing -= km::clamp(p_.capture_pitch * (theta_rate_ - ref_rate_), -p_.capture_max, p_.capture_max) * gate_;
  }
  state_.swing_landing = t.landing;
  Real clearance = p_.clearance;
  if (p_.frontal_limit) clearance = frontal_limiter_.clearance(p_.frontal_gain, p_.clearance_min, p_.clearance_max);
  t.clearance = clearance * gate_;
  state_.clearance = t.clearance;
}

// One leg's PIK values at this phase (see the header): from `from_` to this
// step's targets, the bumps on top, the controllers' terms ramped in.
template <typename Real>
void WalkEngine<Real>::leg_pattern(Side side, const PhaseTerms& t, LegPik<Real>& pik) {
  const Real phi = state_.phase;
  const bool stance = side == state_.stance;
  const LegPik<Real>& f = from_[index(side)];
  const Real a = a_, s = t.s, bump = t.bump, swing_s = t.swing_s, lift = t.lift;
  const Real roll_step = t.roll_step, yaw_step = t.yaw_step, crouch = t.crouch, lean = t.lean, shift = t.shift;

  // Pattern space: leg angles from the vertical; the lean is taken off at
  // the end (pelvis frame = world frame turned by the lean).
  LegPik<Real> q;
  if (stance) {
    q.leg_pitch = mix(f.leg_pitch, a, phi);
    q.shortening = mix(f.shortening, crouch, s) + t.stance_shortening;
    q.foot_pitch = mix(f.foot_pitch, Real(0), s) + t.stance_foot_pitch;
    q.leg_roll = mix(f.leg_roll, -roll_step, s) + shift * bump;
    q.hip_yaw = mix(f.hip_yaw, -yaw_step, s);
    q.foot_roll = mix(f.foot_roll, Real(0), s) + t.stance_foot_roll;
  } else {
    q.leg_pitch = mix(f.leg_pitch, t.landing, swing_s);
    q.shortening = mix(f.shortening, crouch, swing_s) + t.clearance * lift;
    // Levelled: the pelvis is tilted by the trunk's pitch (about +y) and
    // roll (lean right = about +x); the sole turns back by as much.
    q.foot_pitch = mix(f.foot_pitch, -p_.swing_level * (tilt_[0] - lean), swing_s);
    q.foot_roll = mix(f.foot_roll, -p_.swing_level * tilt_[1], swing_s);
    q.leg_roll = mix(f.leg_roll, roll_step + t.side_step, swing_s) + shift * bump;
    q.hip_yaw = mix(f.hip_yaw, yaw_step, swing_s);
  }
  last_[index(side)] = q;
  pik = q;
  pik.leg_pitch -= lean;
  pik.foot_pitch -= lean;
}

template <typename Real>
void WalkEngine<Real>::step(const WalkInput<Real>& in, WalkOutput<Real>& out) {
  ramp_command(in.dt);
  walk_part_done(WalkPart::kCommand);
  measure(in);
  walk_part_done(WalkPart::kStanceAngle);
  const Side swing = other(state_.stance);
  // A strike is the swing sole down on three corners, or on two in two
  // readings running: a scuff of one edge does not end the step.
  const uint8_t bits = static_cast<uint8_t>((in.contacts >> (4 * index(swing))) & 0x0F);
  uint8_t corners = 0;
  for (uint8_t b = bits; b; b = static_cast<uint8_t>(b & (b - 1))) ++corners;
  const bool swing_contact = corners >= 3 || (corners >= 2 && last_corners_ >= 2);
  last_corners_ = corners;
  state_.phase += in.dt / p_.step_period;
  if (state_.phase >= 1) {
    state_.phase = 1;
    waited_ += in.dt;
  }
  if (step_ends(p_.contact_sync && gate_ > 0, p_.sync, state_.phase, waited_, swing_contact)) exchange_legs();
  walk_part_done(WalkPart::kControllers);  // 7.5.1
  PhaseTerms terms;
  phase_terms(terms);
  walk_part_done(WalkPart::kPattern);
  control(terms);
  walk_part_done(WalkPart::kControllers);
  LegPik<Real> pik[2];
  for (uint8_t s = 0; s < 2; ++s) leg_pattern(s == 0 ? Side::kLeft : Side::kRight, terms, pik[s]);
  walk_part_done(WalkPart::kPattern);
  for (uint8_t s = 0; s < 2; ++s) {
    Real q[kLegJoints];
    pik_to_joints(pik[s], q);
    leg_servo_angles(q, out.joints[s]);
    out.shoulder_pitch[s] = -p_.arm_swing * last_[s].leg_pitch;
  }
  walk_part_done(WalkPart::kJoints);
  state_.vx = v_[0];
  state_.vy = v_[1];
  state_.vyaw = v_[2];
  state_.gate = gate_;
}

template class WalkEngine<float>;
template class WalkEngine<double>;

}  // namespace walk

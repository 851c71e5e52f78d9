#include "walk_engine.hpp"

#include "kin_math.hpp"
#include "walk_probe.hpp"

namespace walk {

// No profiler: a test image links its own (walk_probe.hpp).
__attribute__((weak)) void walk_part_done(WalkPart) {}

namespace {

template <typename Real>
__attribute__((always_inline)) inline Real smooth_unit(Real u) {  // 0 -> 1 with zero slope at both ends, u in [0, 1]
  return u * u * (3 - 2 * u);
}

template <typename Real>
Real smooth(Real u) {
  return smooth_unit(km::clamp(u, Real(0), Real(1)));
}

template <typename Real>
__attribute__((always_inline)) inline Real toward(Real x, Real target, Real step) {
  if (x < target - step) return x + step;
  if (x > target + step) return x - step;
  return target;
}

// A ramp's step a cycle. In Fix16 one step of 2^-16 more: dt = 10 ms is
// 655 steps there (0.0099945 s), so a ramp of a whole number of cycles in
// double (the crouch's 100, the gate's, 0.4 m/s at 0.4 m/s^2) would take
// one cycle more, and the walk would start a cycle late (5 mrad on the
// ankles against the double engine, tests/unit/walk_fix16_test.cpp).
template <typename Real>
Real ramp_step(Real step) {
  return step;
}
inline Fix16 ramp_step(Fix16 step) { return Fix16::from_raw(step.raw + 1); }

// x g, with the multiply left out where g is 1 or 0: the gate and the
// stance terms' ramp are 1 through most of a walk and 0 at a step's start,
// and u = 0 at a step's start. The same values as the product (x 1 = x,
// x 0 = 0 but for the sign of a zero).
template <typename Real>
__attribute__((always_inline)) inline Real scaled(Real x, Real g) {
  return g == 1 ? x : (g == 0 ? Real(0) : x * g);
}

template <typename Real>
__attribute__((always_inline)) inline Real mix(Real from, Real to, Real u) {
  return u == 0 ? from : from + (to - from) * u;
}

// atan(x) for the step angles, |x| < 0.4 (A = atan(vx T / 2 l) at 0.6 m/s
// is 0.35): the odd series to x^9 (within 3e-6 at 0.4, against avr-libc's
// 2,840 cycles for atan2); past 0.4 the library's.
template <typename Real>
Real atan_small(Real x) {
  if (x > Real(0.4) || x < Real(-0.4)) return km::atan2(x, Real(1));
  const Real x2 = x * x;
  return x * (Real(1) + x2 * (Real(-1.0 / 3) + x2 * (Real(1.0 / 5) + x2 * (Real(-1.0 / 7) + x2 * Real(1.0 / 9)))));
}

// The engine's constants at the crouch (the leg length, its slope, the
// stance angle's expansion) are taken once, in the kinematics' type: Real
// itself, or for Fix16 Q3.28 (its sines and atan2 integer like it; the
// slopes' differences over 0.02 rad keep their digits).
template <typename Real>
struct Kin {
  using Type = Real;
  static Real in(Real x) { return x; }
  static Real out(Real x) { return x; }
};
template <>
struct Kin<Fix16> {
  using Type = Fixed;
  static Fixed in(Fix16 x) { return to_fixed(x); }
  static Fix16 out(Fixed x) { return to_fix16(x); }
};

template <typename Real>
StanceKinematics<Real> converted(const StanceKinematics<typename Kin<Real>::Type>& k) {
  StanceKinematics<Real> r;
  r.shortening = Kin<Real>::out(k.shortening);
  r.line_offset = Kin<Real>::out(k.line_offset);
  r.line_slope = Kin<Real>::out(k.line_slope);
  r.knee_split = Kin<Real>::out(k.knee_split);
  r.sole_share = Kin<Real>::out(k.sole_share);
  r.sole_cubic = Kin<Real>::out(k.sole_cubic);
  r.line_share = Kin<Real>::out(k.line_share);
  r.u0 = Kin<Real>::out(k.u0);
  r.upper_knee = Kin<Real>::out(k.upper_knee);
  r.lower_knee = Kin<Real>::out(k.lower_knee);
  return r;
}

// The pattern's bumps, sin(pi phase) and sin(pi phase / swing_end): in
// double (and float) turned on by a fixed angle a cycle (walk_engine.hpp's
// Turning), in Fix16 by a table (fix16.hpp: one 16 x 16 multiply, not the
// turn's four of 32 x 32).
template <typename Real>
struct BumpTable {
  static constexpr bool kOn = false;
  static Real sine(Real) { return Real(0); }
};
template <>
struct BumpTable<Fix16> {
  static constexpr bool kOn = true;
  static Fix16 sine(Fix16 u) { return sin_pi_unit(u); }
};

// The lateral catch's flags (WalkEngine::caught_).
constexpr uint8_t kCatchStance = 1;   // this step: pushed towards the stance side
constexpr uint8_t kCatchSwing = 2;    // this step: pushed towards the swing side
constexpr uint8_t kCatchOutward = 4;  // this step: the swing leg steps out after a stance-side catch
// The sagittal catch's (WalkEngine::sag_): the steps left in its low bits.
constexpr uint8_t kSagSteps = 3;    // the count's mask
constexpr uint8_t kSagLifted = 8;   // this step's swing foot has been off the ground
constexpr uint8_t kSagFirst = 16;   // this step is the one the push came in
constexpr uint8_t kSagBack = 32;    // pushed from the front: pitched back

// The phase's bin of the sagittal catch's course (8 bins), phase in [0, 1]
// (1, the wait for the strike, in the last bin); in Fix16 a shift.
constexpr uint8_t kBins = 8;
template <typename Real>
inline uint8_t course_bin(Real phase) {
  const int b = static_cast<int>(phase * Real(kBins));
  return static_cast<uint8_t>(b < 0 ? 0 : (b >= kBins ? kBins - 1 : b));
}
inline uint8_t course_bin(Fix16 phase) {
  const int32_t b = phase.raw >> 13;  // / (2^16 / 8)
  return static_cast<uint8_t>(b < 0 ? 0 : (b >= kBins ? kBins - 1 : b));
}

inline Side other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
inline uint8_t index(Side s) { return s == Side::kLeft ? 0 : 1; }

}  // namespace

template <typename Real>
WalkEngine<Real>::WalkEngine(const WalkParameters<Real>& p)
    : p_(p), v_{0, 0, 0}, gate_(0), crouched_(0), waited_(0), swing_phase_(0), last_corners_(0), pushed_(0), caught_(0), sag_(0), course_steps_(0), tilt_{0, 0}, rate_{0, 0}, theta_rate_(0),
      ref_rate_(0), phase_for_{-1, -1, -1, -1, -1}, per_dt_(0), per_period_(0), per_swing_end_(1), phase_step_(0),
      crouch_step_(0), gate_step_(0), from_{}, last_{} {
  static_assert(kCourseBins == kBins, "course_bin's bins");
  for (uint8_t b = 0; b < kCourseBins; ++b) course_[b] = spread_[b] = 0;
  bump_.start();
  lift_.start();
  take_rates(WalkInput<Real>().dt);
  state_ = WalkState<Real>{};
  state_.stance = Side::kLeft;
  using K = Kin<Real>;
  using KReal = typename K::Type;
  const KReal crouch = K::in(p_.crouch), h = KReal(0.01);
  leg_length_ = K::out(pik_leg_length(crouch, p_.geometry));
  length_slope_ = K::out((pik_leg_length(crouch + h, p_.geometry) - pik_leg_length(crouch - h, p_.geometry)) / (2 * h));
  shortening_per_m_ = 1 / length_slope_;
  inverse_length_ = 1 / leg_length_;
  // omega_0 = sqrt(g / l): eq. 7.16 with l' = 0 linearised about the vertical, theta'' = (g / l) theta.
  inverse_omega_ = km::sqrt(leg_length_ * Real(1 / 9.81));
  stance_kin_ = converted<Real>(stance_kinematics(crouch, p_.geometry));
  angle_for_[0] = angle_for_[1] = angle_for_[2] = -1;  // no speed yet: taken at the first step
  a_ = b_ = width_now_ = width_legs_ = 0;
  width_for_[0] = width_for_[1] = -1;
}

template <typename Real>
void WalkEngine<Real>::set_command(const WalkCommand<Real>& c) {
  command_.vx = km::clamp(c.vx, -p_.max_vx, p_.max_vx);
  command_.vy = km::clamp(c.vy, -p_.max_vy, p_.max_vy);
  command_.vyaw = km::clamp(c.vyaw, -p_.max_vyaw, p_.max_vyaw);
}

template <typename Real>
void WalkEngine<Real>::ramp_command(Real dt) {
  const bool asked = command_.vx != 0 || command_.vy != 0 || command_.vyaw != 0;
  const bool moving = v_[0] != 0 || v_[1] != 0 || v_[2] != 0;
  // Step in place first, move off once the stepping is established; come
  // to rest first, then let the stepping die out. (Each ramp's step, a
  // multiply or a division, only while the value moves.)
  const bool ready = crouched_ >= 1 && gate_ >= 1;
  const Real vx = ready ? command_.vx : Real(0), vy = ready ? command_.vy : Real(0);
  const Real vyaw = ready ? command_.vyaw : Real(0);
  if (v_[0] != vx) v_[0] = toward(v_[0], vx, ramp_step(p_.accel_x * dt));
  if (v_[1] != vy) v_[1] = toward(v_[1], vy, ramp_step(p_.accel_y * dt));
  if (v_[2] != vyaw) v_[2] = toward(v_[2], vyaw, ramp_step(p_.accel_yaw * dt));
  if (crouched_ != 1) crouched_ = toward(crouched_, Real(1), crouch_step_);
  // The width only while stepping (gate_ 1): standing, both soles are down.
  if (width_legs_ != width_now_ && gate_ >= 1) width_legs_ = toward(width_legs_, width_now_, ramp_step(p_.width_rate * dt));
  const bool step = crouched_ >= 1 && (asked || moving);
  const Real gate_target = step ? Real(1) : Real(0);
  if (gate_ != gate_target) gate_ = toward(gate_, gate_target, gate_step_);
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
  const uint8_t st = index(state_.stance);
  sample_leg(st, in);
  const Real ahead = in.joints_age * per_dt_;  // in sample intervals
  theta_rate_ = sagittal_[st].samples < 2 ? Real(0) : (sagittal_[st].last - sagittal_[st].previous) * per_dt_;
  state_.theta_s = sagittal_[st].extrapolate(ahead);
  state_.beta = frontal_[st].extrapolate(ahead);
  frontal_limiter_.sample(state_.beta);
}

// One leg's stance angles into its predictors. The stance leg's every
// cycle; the swing leg's only in the cycle its step ends (exchange_legs):
// its predictors' two samples as the new stance leg's are that one and the
// next cycle's, so the ones before never count.
template <typename Real>
void WalkEngine<Real>::sample_leg(uint8_t s, const WalkInput<Real>& in) {
  const bool upright = p_.stance_from_imu && in.imu_valid;
  const StanceAngles<Real> a = upright ? stance_angles_pik_upright(in.joints[s], in.trunk_pitch, in.trunk_roll, stance_kin_)
                                       : stance_angles_pik(in.joints[s], stance_kin_);
  sagittal_[s].add(a.sagittal, in.dt);
  frontal_[s].add(a.frontal, in.dt);
}

template <typename Real>
void WalkEngine<Real>::exchange_legs(const WalkInput<Real>& in) {
  // The swing leg's sample of this cycle (measure() took the stance
  // leg's); no reading, no line to extrapolate along.
  const uint8_t swing = index(other(state_.stance));
  if (in.joints_valid) {
    sample_leg(swing, in);
  } else {
    sagittal_[swing].reset();
    frontal_[swing].reset();
  }
  for (uint8_t s = 0; s < 2; ++s) from_[s] = last_[s];
  state_.stance = other(state_.stance);
  state_.phase = swing_phase_ = 0;
  bump_.start();
  lift_.start();
  waited_ = 0;
  last_corners_ = 0;
  ++state_.steps;
  if (pushed_ != 0) --pushed_;
  // The course is learned over the steps of a walk; it arms once learned.
  if (gate_ <= 0) course_steps_ = 0;
  else if (course_steps_ < 255) ++course_steps_;
  caught_ = (caught_ & kCatchStance) ? kCatchOutward : 0;
  const uint8_t sag_left = sag_ & kSagSteps;  // the sagittal catch's steps: one done, the lift and first flags cleared
  sag_ = sag_left > 1 ? static_cast<uint8_t>((sag_left - 1) | (sag_ & kSagBack)) : 0;
  if (state_.stance == Side::kLeft) frontal_limiter_.end_cycle(p_.frontal_smoothing);
}

template <typename Real>
void WalkEngine<Real>::phase_terms(PhaseTerms& t) {
  const Real phi = state_.phase, T = p_.step_period;
  t.s = smooth_unit(phi);  // the phase is in [0, 1]
  t.rest_s = 1 - t.s;
  t.bump = BumpTable<Real>::kOn ? BumpTable<Real>::sine(phi) : bump_.sin;
  Real swing_u = swing_phase_ * per_swing_end_;  // the phase but for a hurried swing (sag_hurry)
  if (swing_u > 1) swing_u = 1;  // (the phase is never negative)
  t.swing_s = smooth_unit(swing_u);
  t.rest_swing_s = 1 - t.swing_s;
  t.lift = BumpTable<Real>::kOn ? BumpTable<Real>::sine(swing_u) : lift_.sin;
  t.ramp_in = phi < Real(0.15) ? smooth_unit(phi * Real(1 / 0.15)) : Real(1);
  // A = atan(vx T / 2 / l), b = atan(vy T / l): only when the speeds move.
  if (v_[0] != angle_for_[0] || v_[1] != angle_for_[1] || T != angle_for_[2]) {
    if (v_[0] != angle_for_[0] || T != angle_for_[2]) {
      a_ = atan_small(v_[0] * T * Real(0.5) * inverse_length_);
      ref_rate_ = 2 * a_ * per_period_;  // 2 A / T
    }
    if (v_[1] != angle_for_[1] || T != angle_for_[2]) b_ = atan_small(v_[1] * T * inverse_length_);
    angle_for_[0] = v_[0];
    angle_for_[1] = v_[1];
    angle_for_[2] = T;
  }
  if (v_[0] != width_for_[0] || v_[2] != width_for_[1]) {
    // The stance narrows with the speed and the turn (width_vx, width_fade,
    // width_per_yaw); taken again only when vx or vyaw moves.
    width_for_[0] = v_[0];
    width_for_[1] = v_[2];
    width_now_ = 0;
    if (p_.width != 0) {
      const Real vx = km::fabs(v_[0]), over = vx + p_.width_per_yaw * km::fabs(v_[2]) - p_.width_vx;
      const Real in = km::clamp(p_.width_fade * (vx - p_.width_from), Real(0), Real(1));
      const Real out = over <= 0 ? Real(1) : km::clamp(Real(1) - p_.width_fade * over, Real(0), Real(1));
      width_now_ = p_.width * (in < out ? in : out);
    }
  }
  const Real c = v_[2] * T;
  // The lead step of a sideways step or a turn is the one whose swing leg
  // is on the side it goes to; the closing step brings both legs back.
  const bool swing_left = state_.stance == Side::kRight;
  t.roll_step = (swing_left == (b_ > 0)) ? b_ : Real(0);
  t.yaw_step = (swing_left == (c > 0)) ? c : Real(0);
  const Real crouched = crouched_ >= 1 ? Real(1) : smooth(crouched_);
  t.crouch = scaled(p_.crouch, crouched);
  t.lean = 0;
  if (p_.torso_lean != 0 || p_.lean_per_vx != 0) t.lean = p_.torso_lean * crouched + p_.lean_per_vx * v_[0];
  t.shift = scaled(p_.sway, gate_) * t.bump;
  if (state_.stance == Side::kLeft) t.shift = -t.shift;
  t.width = width_legs_;
}

// The controllers' terms (fig. 7.7's Controller block) on the stance angle,
// for leg_pattern: the stance leg's ankle and length, the swing leg's
// landing and clearance.
template <typename Real>
void WalkEngine<Real>::control(PhaseTerms& t) {
  const Real a = a_, theta_s = state_.theta_s;
  state_.theta_ref = -a + 2 * a * state_.phase;
  t.hold = 0;
  if (p_.sag_tilt > 0 && gate_ > 0) {
    // The sagittal catch: the pitch ahead off the walk's own course at
    // this phase by more than its level, forward or back.
    const Real ahead = tilt_[0] - t.lean + p_.sag_lead * rate_[0];
    Real deviation = ahead, level = p_.sag_tilt;
    bool armed = true;
    if (p_.sag_learn > 0) {
      const uint8_t b = course_bin(state_.phase);
      deviation = ahead - course_[b];
      level += p_.sag_spread * spread_[b];
      armed = course_steps_ >= kCourseWarm;
      if ((sag_ & kSagSteps) == 0 && (caught_ & (kCatchStance | kCatchSwing)) == 0) {
        // Learned while no catch runs, by at most the level: a push the
        // catch misses moves the course and its spread only a little.
        const Real d = km::clamp(deviation, -level, level);
        course_[b] += p_.sag_learn * d;
        spread_[b] += p_.sag_learn * (km::fabs(d) - spread_[b]);
      }
    }
    state_.sag_deviation = deviation;
    state_.sag_level = level;
    // Not while the lateral catch takes a push from the side (its step
    // and the one out after it): the trunk pitches in that catch too.
    if (gate_ >= 1 && armed && (sag_ & kSagSteps) == 0 && caught_ == 0 && (deviation > level || deviation < -level)) {
      // Pitched back (a push from the front) sag_steps_back steps: the COM,
      // behind the stance foot, drifts back over two steps' landings.
      const Real steps = deviation < 0 ? p_.sag_steps_back : p_.sag_steps;
      const uint8_t n = steps >= 3 ? 3 : (steps >= 2 ? 2 : 1);
      sag_ = static_cast<uint8_t>((sag_ & kSagLifted) | kSagFirst | n | (deviation < 0 ? kSagBack : 0));
      ++state_.sag_catches;
    }
    if (sag_ & kSagSteps) {
      // The pattern's progress stopped by sag_hold: the reference (eqs.
      // 7.28, 7.31) and the stance leg (leg_pattern) go to the measured
      // stance angle.
      t.hold = p_.sag_hold;
      state_.theta_ref = mix(state_.theta_ref, theta_s, t.hold);
    }
  }
  const Real theta_ref = state_.theta_ref;
  const Real in = scaled(t.ramp_in, gate_);  // the stance terms ramp in over the step's first 15 %
  t.stance_foot_pitch = t.stance_foot_roll = t.stance_shortening = 0;
  if (p_.ankle_control) {
    state_.ankle_offset = scaled(-ankle_torque(p_.ankle_kp, theta_ref, theta_s), in);
    t.stance_foot_pitch = state_.ankle_offset;
  }
  if (p_.stance_length_control) {
    const Real dl = stance_length_change(p_.stance_ke, p_.stance_ktheta, theta_s, theta_ref);
    state_.stance_change = dl;
    t.stance_shortening = scaled(dl * shortening_per_m_, in);
  }
  t.side_step = 0;
  if (p_.gyro_damping) {
    // Falling forward (pitch rate +): the toes down push the body back;
    // falling right (roll rate +): the sole's right edge down pushes it left.
    t.stance_foot_pitch += scaled(p_.gyro_pitch * rate_[0], in);
    t.stance_foot_roll = scaled(p_.gyro_roll * rate_[1], in);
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
    t.side_step = scaled(km::clamp(t.side_step, -p_.gyro_step_max, outward), gate_);
  else
    t.side_step = scaled(km::clamp(t.side_step, -outward, p_.gyro_step_max), gate_);
  t.landing = -a;
  if (p_.step_length_control) {
    if (p_.step_energy) {
      // Fig. 7.11: the stance's pendulum energy from theta_s and its rate
      // against the pattern's own at this phase (theta_ref, 2 A / T), its
      // low-passed error sets the step (7.5.3's first variant).
      const Real omega2 = Real(9.81) * inverse_length_;  // g / l
      energy_.sample(pendulum_energy(omega2, theta_s, theta_rate_), pendulum_energy(omega2, theta_ref, ref_rate_),
                     p_.energy_smoothing);
      t.landing = -a + scaled(energy_.landing_change(p_.energy_gain, p_.energy_max), gate_);
    } else {
      t.landing = symmetric_swing_angle(scaled(p_.step_gain, gate_), -a, theta_s, theta_ref);  // eq. 7.29
    }
  }
  if (p_.capture_step && p_.capture_pitch != 0) {
    // The capture point's offset, (theta_s rate) / omega_0, as an angle:
    // running faster than the reference, the foot lands further forward.
    t.landing -= scaled(km::clamp(p_.capture_pitch * (theta_rate_ - ref_rate_), -p_.capture_max, p_.capture_max), gate_);
  }
  if (p_.upright != 0) {
    // The push reflex: the landing upright while the trunk is tilted past
    // push_tilt and for two steps after (pushed_ counts the exchanges).
    if (km::fabs(tilt_[0]) > p_.push_tilt || km::fabs(tilt_[1]) > p_.push_tilt) pushed_ = 3;
    if (pushed_ != 0 || p_.push_tilt <= 0) {
      const Real u = p_.upright * gate_;
      t.landing -= u * tilt_[0];    // pitched forward, the foot lands further ahead
      t.side_step -= u * tilt_[1];  // rolled right, the foot lands further right
    }
  }
  if (sag_ & kSagSteps) {
    // The sagittal catch's landing: the capture point (of the stance's
    // inverted pendulum, eq. 7.16 with l' = 0 linearised: x_com + v /
    // omega_0, where the COM comes to rest over the foot), here the pattern's landing -A for
    // the pattern's own speed (the stance angle's rate 2A/T) moved by the
    // rate's error over omega_0 (the COM's velocity error l theta_s' over
    // omega_0, over l as an angle): pushed from the front (slower) the foot
    // lands further back, from behind further ahead. In the world's frame:
    // the goals are the pelvis's, tilted by the trunk's pitch (less the
    // pattern's lean), which is taken off.
    const Real cp = km::clamp(p_.sag_gain * (theta_rate_ - ref_rate_) * inverse_omega_, -p_.sag_max, p_.sag_max);
    t.landing = -a - cp - scaled(tilt_[0] - t.lean, p_.sag_pitch);
  }
  state_.swing_landing = t.landing;
  Real clearance = p_.clearance;
  if (p_.frontal_limit) clearance = frontal_limiter_.clearance(p_.frontal_gain, p_.clearance_min, p_.clearance_max);
  // Pushed from the front the swing foot, behind, comes down in the step the
  // push came in (sag_clearance of its lift); from behind it swings on.
  if ((sag_ & kSagFirst) && (sag_ & kSagBack)) clearance = scaled(clearance, p_.sag_clearance);
  if (p_.catch_tilt > 0 && gate_ >= 1) {
    // The lateral catch: the roll ahead towards the stance side (rolled
    // left is roll -, the left swing leg goes out with leg roll +).
    const bool stance_left = state_.stance == Side::kLeft;
    const Real ahead = tilt_[1] + p_.catch_lead * rate_[1];
    const Real toward = stance_left ? -ahead : ahead;
    // Walking sideways the body rocks further by the side step's angle.
    const Real level = p_.catch_tilt + km::fabs(b_);
    const uint8_t was = caught_;
    if (toward > level && !(caught_ & kCatchOutward)) caught_ |= kCatchStance;
    if (toward < -level) caught_ |= kCatchSwing;
    if ((caught_ & (kCatchStance | kCatchSwing)) != (was & (kCatchStance | kCatchSwing))) ++state_.side_catches;
    if (caught_ & kCatchStance) clearance = 0;  // the swing foot straight down
    if (caught_ & (kCatchSwing | kCatchOutward)) t.side_step += stance_left ? -p_.catch_step : p_.catch_step;
  }
  t.clearance = scaled(clearance, gate_);
  state_.clearance = t.clearance;
}

// One leg's PIK values at this phase (see the header): from `from_` to this
// step's targets, the bumps on top, the controllers' terms ramped in.
template <typename Real>
void WalkEngine<Real>::leg_pattern(Side side, const PhaseTerms& t) {
  const Real phi = state_.phase;
  const bool stance = side == state_.stance;
  const LegPik<Real>& f = from_[index(side)];
  const Real s = t.s, swing_s = t.swing_s;

  // Pattern space: leg angles from the vertical; the lean is taken off in
  // step() (pelvis frame = world frame turned by the lean). A value
  // going to 0 is f (1 - u). Into last_, the next step's `from_`.
  LegPik<Real>& q = last_[index(side)];
  if (stance) {
    q.leg_pitch = mix(f.leg_pitch, a_, phi);
    // The sagittal catch: towards the measured stance angle (within sag_max
    // of the pattern's range: on a stance foot in the air it runs away).
    if (t.hold != 0) q.leg_pitch = mix(q.leg_pitch, km::clamp(state_.theta_s, -a_ - p_.sag_max, a_ + p_.sag_max), t.hold);
    q.shortening = mix(f.shortening, t.crouch, s) + t.stance_shortening;
    q.foot_pitch = scaled(f.foot_pitch, t.rest_s) + t.stance_foot_pitch;
    // The feet apart (fig. 8.1's opening angle): the stance leg holds its
    // own width, out with roll + on the left.
    const Real w = side == Side::kLeft ? t.width : -t.width;
    if (t.roll_step != 0) q.leg_roll = mix(f.leg_roll, w - t.roll_step, s) + t.shift;
    else q.leg_roll = (w != 0 ? mix(f.leg_roll, w, s) : scaled(f.leg_roll, t.rest_s)) + t.shift;
    q.hip_yaw = t.yaw_step != 0 ? mix(f.hip_yaw, -t.yaw_step, s) : scaled(f.hip_yaw, t.rest_s);
    q.foot_roll = scaled(f.foot_roll, t.rest_s) + t.stance_foot_roll;
  } else {
    q.leg_pitch = mix(f.leg_pitch, t.landing, swing_s);
    q.shortening = mix(f.shortening, t.crouch, swing_s) + scaled(t.clearance, t.lift);
    if (p_.swing_level != 0) {
      // Levelled: the pelvis is tilted by the trunk's pitch (about +y) and
      // roll (lean right = about +x); the sole turns back by as much.
      q.foot_pitch = mix(f.foot_pitch, -p_.swing_level * (tilt_[0] - t.lean), swing_s);
      q.foot_roll = mix(f.foot_roll, -p_.swing_level * tilt_[1], swing_s);
    } else {
      q.foot_pitch = scaled(f.foot_pitch, t.rest_swing_s);
      q.foot_roll = scaled(f.foot_roll, t.rest_swing_s);
    }
    q.leg_roll = mix(f.leg_roll, t.roll_step + t.side_step + (side == Side::kLeft ? t.width : -t.width), swing_s) + t.shift;
    q.hip_yaw = t.yaw_step != 0 ? mix(f.hip_yaw, t.yaw_step, swing_s) : scaled(f.hip_yaw, t.rest_swing_s);
  }
}

// Divisions and sines only when dt, T, swing_end or the ramps' times
// change (the constructor takes them for WalkInput's 10 ms).
template <typename Real>
void WalkEngine<Real>::take_rates(Real dt) {
  phase_for_[0] = dt;
  phase_for_[1] = p_.step_period;
  phase_for_[2] = p_.swing_end;
  phase_for_[3] = p_.crouch_time;
  phase_for_[4] = p_.start_time;
  crouch_step_ = ramp_step(dt / p_.crouch_time);
  gate_step_ = ramp_step(dt / p_.start_time);
  per_dt_ = dt > 0 ? Real(1) / dt : Real(0);
  per_period_ = Real(1) / p_.step_period;
  per_swing_end_ = Real(1) / p_.swing_end;
  phase_step_ = dt * per_period_;
  bump_.set_step(Real(km::kPi) * phase_step_);
  lift_.set_step(Real(km::kPi) * phase_step_ * per_swing_end_);
}

template <typename Real>
void WalkEngine<Real>::step(const WalkInput<Real>& in, WalkOutput<Real>& out) {
  if (in.dt != phase_for_[0] || p_.step_period != phase_for_[1] || p_.swing_end != phase_for_[2] ||
      p_.crouch_time != phase_for_[3] || p_.start_time != phase_for_[4])
    take_rates(in.dt);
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
  if (corners == 0 && p_.sag_tilt > 0) sag_ |= kSagLifted;
  // Caught by the sagittal catch the swing hurries (sag_hurry): the
  // capture step lands sooner; the stance leg keeps the pattern's pace.
  const bool hurried = (sag_ & kSagSteps) != 0 && p_.sag_hurry > 0;
  state_.phase += phase_step_;
  swing_phase_ += hurried ? phase_step_ + phase_step_ * p_.sag_hurry : phase_step_;
  if (!BumpTable<Real>::kOn) {
    bump_.advance();
    const Real swing_u = swing_phase_ * per_swing_end_;
    if (swing_u >= 1) {
      lift_.stop();
    } else if (hurried) {
      // Not the fixed turn: taken anew at the hurried swing's phase (the
      // host's double engine; Fix16's are a table).
      lift_.sin = km::sin(Real(km::kPi) * swing_u);
      lift_.cos = km::cos(Real(km::kPi) * swing_u);
    } else {
      lift_.advance();
    }
  }
  if (state_.phase >= 1) {
    state_.phase = 1;
    bump_.stop();
    waited_ += in.dt;
  }
  // The delayed heel strike (thesis 8.3.1): the sync's wait is up (the
  // legs would be exchanged now) but the swing sole is not down and the
  // roll ahead is still past catch_delay towards the stance foot (plus the
  // side step's angle, as the catch's level): the COM has not swung back,
  // a push towards the stance side. Caught as the lateral catch's stance
  // side, the step waits for the strike (below) and the next swing leg
  // steps out. In the walks of docs/walking.md the roll ahead is below
  // 0.07 rad at such a wait's end; after a 2 N s push 0.17-0.21.
  bool delayed = false;  // rolled towards the stance foot past catch_delay at the step's end
  if (p_.catch_tilt > 0 && p_.catch_delay > 0 && gate_ >= 1 && state_.phase >= 1) {
    const Real ahead = tilt_[1] + p_.catch_lead * rate_[1];
    delayed = (state_.stance == Side::kLeft ? -ahead : ahead) > p_.catch_delay + km::fabs(b_);
    if (delayed && corners == 0 && waited_ >= p_.sync.max_wait && (caught_ & (kCatchStance | kCatchOutward)) == 0) {
      caught_ |= kCatchStance;
      ++state_.side_catches;
    }
  }
  // A caught step (the lateral catch) ends at the strike whatever the phase.
  const bool caught = (caught_ & (kCatchStance | kCatchSwing)) != 0 && swing_contact;
  // So does a step of the sagittal catch once its swing foot has been up.
  const bool sag_caught = (sag_ & kSagSteps) != 0 && (sag_ & kSagLifted) != 0 && swing_contact;
  // Caught towards the stance side and still rolled that way, the step
  // waits for the strike (up to catch_wait past its end): the swing foot
  // comes down, the loaded stance foot is not lifted (8.3.1's delayed heel
  // strike). Rolled back, the sync's wait as ever.
  const bool held = delayed && (caught_ & kCatchStance) != 0 && waited_ < p_.catch_wait;
  if (caught || sag_caught || (!held && step_ends(p_.contact_sync && gate_ > 0, p_.sync, state_.phase, waited_, swing_contact)))
    exchange_legs(in);
  walk_part_done(WalkPart::kControllers);  // 7.5.1
  PhaseTerms terms;
  phase_terms(terms);
  walk_part_done(WalkPart::kPattern);
  control(terms);
  walk_part_done(WalkPart::kControllers);
  for (uint8_t s = 0; s < 2; ++s) leg_pattern(s == 0 ? Side::kLeft : Side::kRight, terms);
  walk_part_done(WalkPart::kPattern);
  for (uint8_t s = 0; s < 2; ++s) {
    // PIK to the seven servos (pik_to_joints, leg_servo_angles): the two
    // knee servos take the shortening each; the lean turns the hip pitch
    // and cancels in the ankle's (foot pitch - leg pitch).
    const LegPik<Real>& p = last_[s];
    Real* servo = out.joints[s];
    servo[0] = p.hip_yaw;
    servo[1] = p.leg_roll;
    // (The feet apart by `width` are in the legs' roll, leg_pattern; the
    // sole stays parallel to the pelvis.)
    servo[2] = p.leg_pitch - p.shortening;
    if (terms.lean != 0) servo[2] -= terms.lean;
    servo[3] = servo[4] = p.shortening;
    servo[5] = p.foot_pitch - p.leg_pitch - p.shortening;
    servo[6] = p.foot_roll - servo[1];
    out.shoulder_pitch[s] = -p_.arm_swing * p.leg_pitch;
  }
  walk_part_done(WalkPart::kJoints);
  state_.vx = v_[0];
  state_.vy = v_[1];
  state_.vyaw = v_[2];
  state_.gate = gate_;
}

template class WalkEngine<float>;
template class WalkEngine<double>;
template class WalkEngine<Fix16>;

}  // namespace walk

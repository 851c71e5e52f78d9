// The walking engine (thesis 7.5, fig. 7.7): the walk pattern generator in
// PIK space (pik.hpp), the energizer and the controllers of
// walk_controllers.hpp, fed back by the stance angle (stance_angle.hpp).
// One call a control period (10 ms): measured joints and foot contacts in,
// the fourteen leg servo goals out.
//
// A step (thesis 6.1) is one swing of one leg, phase 0 -> 1 over
// step_period; the legs exchange roles at its end. Per leg and step every
// PIK value runs from where the last step left it ("from") to this step's
// target, plus a bump of sin(pi phase) (the swing leg's lift, the lateral
// COM shift): continuous at every exchange however early or late it comes.
//   stance leg  leg angle from -A to +A linearly (the body moves on at a
//               constant speed), shortening at the crouch (+ eq. 7.31),
//               foot pitch + the ankle torque of eq. 7.28
//   swing leg   leg angle to -A (+ eq. 7.29, or fig. 7.11's energy
//               feedback with step_energy), shortening + the clearance
//               (8.3.2), smooth in and out, done by swing_end: a rapid
//               swing, then the step waits for the strike (7.5.1)
//   both        leg roll +- the lateral COM shift; sideways steps and turns
//               as a lead step (the leading leg out, the stance leg in) and
//               a closing step (both back to 0)
// with A = atan(vx T / 2 / leg length) for a step of vx T. Commands ramp at
// the acceleration limits; stepping starts (the shift and the lift ramp in)
// before the robot moves off and stops after it has come to rest.
//
// Target code: no heap, no STL; Real is double on the host, Fix16 (Q15.16,
// fix16.hpp) on the ATmega128 (issue 6's cycle: docs/walking.md), float
// also builds.
#pragma once
#include "pik.hpp"
#include "stance_angle.hpp"
#include "kin_math.hpp"
#include "walk_controllers.hpp"

namespace walk {

template <typename Real>
struct WalkCommand {
  Real vx = 0;    // m/s forward
  Real vy = 0;    // m/s to the left
  Real vyaw = 0;  // rad/s counter-clockwise
};

template <typename Real>
struct WalkParameters {
  // Pattern.
  Real step_period = Real(0.271);  // s, one step (half a gait cycle)
  Real crouch = Real(0.439);       // rad of shortening while walking (knees 0.88 rad in all)
  Real crouch_time = Real(1.0);   // s from standing straight to the crouch
  Real clearance = Real(0.4);     // rad of extra swing shortening at mid-swing
  Real swing_end = Real(0.991);    // the swing is done at this phase; then the foot waits for the strike
  Real swing_level = Real(0);     // the swing sole levelled against the IMU's tilt (0 = parallel to the pelvis)
  Real arm_swing = Real(0.148);    // shoulder pitch per rad of the same leg's angle, opposite
  Real sway = Real(0.069);       // rad, the lateral COM shift's leg roll at mid-step
  Real torso_lean = Real(0);      // rad forward
  Real lean_per_vx = Real(0);     // rad per m/s more
  Real start_time = Real(1.0);    // s for the shift and the lift to ramp in or out
  Real accel_x = Real(0.4), accel_y = Real(0.3), accel_yaw = Real(1.5);  // m/s^2, rad/s^2
  Real max_vx = Real(0.6), max_vy = Real(0.3), max_vyaw = Real(1.5);
  // Controllers (thesis 7.5, 8.3.2); each one switchable.
  bool stance_from_imu = true;      // the stance angle upright by the IMU's tilt, or in the sole's frame
  bool contact_sync = true;
  ContactSync<Real> sync = {Real(0.618), Real(0.06)};
  bool ankle_control = true;
  Real ankle_kp = Real(1.068);       // rad of foot pitch per rad of error (the servo turns it into torque)
  bool step_length_control = true;
  Real step_gain = Real(0.365);      // 1 = eq. 7.29 in full
  // 7.5.3's first variant (fig. 7.11), off by default: the step length from
  // the estimated energy's error (walk_controllers.hpp's
  // EnergyStepControl) instead of eq. 7.29; `--walk-set step_control=energy`.
  bool step_energy = false;
  Real energy_gain = Real(0.1);        // rad of landing per rad^2/s^2 of energy error
  Real energy_smoothing = Real(0.05);  // the low-pass's share a cycle (about a step's average)
  Real energy_max = Real(0.15);        // rad either way
  bool stance_length_control = true;
  Real stance_ke = Real(0.029);     // m per rad
  Real stance_ktheta = Real(20);    // 1/rad
  // Beyond the thesis: the trunk's rates from the IMU's gyros damp the
  // stance ankle (docs/walking.md says why).
  bool gyro_damping = true;
  Real gyro_pitch = Real(0.092), gyro_roll = Real(0.17);  // rad of stance foot pitch/roll per rad/s
  Real gyro_step = Real(0.051);       // rad of swing leg roll per rad/s of roll rate: the foot where the body goes
  Real gyro_step_max = Real(0.15);  // rad
  // Beyond the thesis: a capture-point-like step, the swing leg landing
  // further along where the stance angle runs faster than the pattern's
  // (a push from behind) or slower (from the front).
  bool capture_step = true;
  // Off by default (gains 0): on, the pushes survive more often, but the
  // 0.45 m/s walk and the sideways steps do not (docs/walking.md).
  Real capture_pitch = Real(0);  // rad of landing per rad/s of stance angle rate error (s)
  Real capture_max = Real(0.25);   // rad
  // Beyond the thesis: the sagittal catch (docs/walking.md), on by default.
  // The trigger is phase-relative: the trunk's pitch sag_lead s ahead
  // (pitch - lean + sag_lead x its rate) against the walk's own course at
  // this phase of the step. The course (the mean of that pitch ahead) and
  // its spread (the mean absolute deviation from it) are learned online in
  // kCourseBins bins of the phase, each cycle's bin moving by sag_learn of
  // the deviation (clipped to the trigger's level, so a missed push moves
  // them little; not while a catch, sagittal or lateral, runs). A
  // deviation past sag_tilt + sag_spread x the bin's spread either way is
  // a push from the front (pitched back of the course) or from behind (the
  // push, on the trunk above the COM, turns it first); armed once the
  // course has been learned over kCourseWarm steps of this walk, and not
  // while the lateral catch takes a push (its step and the one out after
  // it). sag_learn 0 is the absolute trigger of before (the course and the
  // spread stay 0: the pitch ahead itself past sag_tilt; it was
  // sag_tilt=0.33 with sag_lead=0.15, off by default: the 0.45 m/s walk's
  // own pitching reached it). Caught, for this step and sag_steps - 1
  // more (pitched back, a push from the front: sag_steps_back - 1), the
  // swing foot lands at the capture point (the landing -A minus
  // sag_gain x (theta_s' - 2A/T) / omega_0, at most sag_max either way) in
  // the world's frame (sag_pitch of the trunk's pitch taken off), the
  // stance leg follows the measured stance angle by sag_hold (0 = the
  // pattern's -A..A; 1 = the pattern's progress stopped, the trunk held
  // upright over the stance leg), the swing foot's lift kept by
  // sag_clearance, the swing hurried by sag_hurry (0: tried, not kept),
  // and the step ends at the swing foot's strike at any phase once it has
  // been off the ground. sag_tilt 0 = off. The trigger's four values are
  // those that take no catch in the walks of docs/walking.md's table nor in
  // the attacker's ten matches but at a fall, and catch a 2 N s push from
  // the front or behind within 0.01-0.1 s (a replay of logged walks, then
  // the push matrix); the response's are the small grid's of before.
  Real sag_tilt = Real(0.12);      // rad past sag_spread x the bin's spread
  Real sag_spread = Real(4);       // the bin's mean absolute deviations on top of sag_tilt
  Real sag_learn = Real(0.2);      // the bin's share of its deviation a cycle (0 = the absolute trigger)
  Real sag_lead = Real(0.1);       // s
  Real sag_gain = Real(0.5);       // 1 = the capture point, (v / omega_0)
  Real sag_max = Real(0.35);       // rad
  Real sag_hold = Real(0.25);
  Real sag_clearance = Real(0);    // pushed from the front only, the step the push came in
  Real sag_steps = Real(2);       // the steps caught pitched forward (a push from behind), this one included
  Real sag_steps_back = Real(3);  // and pitched back (a push from the front): the COM drifts back over more steps
  Real sag_pitch = Real(0.5);      // the share of the trunk's pitch taken off the landing (1 = the pelvis's)
  Real sag_hurry = Real(0);        // the swing this much faster while caught (1 = twice: a rapid capture step)
  // ... and sideways: past a dead band of the roll rate (the sway's own
  // rocking), the swing foot lands out to the side the body rolls to, far
  // out (capture_roll_max) when that is away from the stance foot, little
  // (gyro_step_max) when it would cross in front of it.
  Real capture_roll = Real(0);              // rad of leg roll per rad/s past the band
  Real capture_roll_band = Real(0.4);       // rad/s
  Real capture_roll_max = Real(0.35);       // rad
  // Beyond the thesis, off by default: the push reflex (docs/walking.md).
  // Eq. 7.29's landing and the side step are angles from the vertical (the
  // stance angle is upright by the IMU), the legs' goals are in the
  // pelvis's frame: a tilted trunk carries the swing foot with it (rolled
  // right 10 deg, the right foot lands 5 cm further in). `upright` takes
  // that share of the IMU's pitch and roll off the landing; while the trunk
  // is tilted past `push_tilt` (rad), and for the next two steps. 0 = off;
  // push_tilt 0 = always (that costs the walk's speed).
  Real upright = Real(0);
  Real push_tilt = Real(0);
  // The feet apart (thesis 8.1, fig. 8.1: the frontal model's leg opening
  // angle alpha): both leg rolls out by `width` (rad) at the crouch, the
  // soles kept parallel to the pelvis. A wider opening loses more of the
  // frontal energy at each strike (eq. 7.7's cos^2 alpha in the frontal
  // plane) and puts the stance foot's outer edge further from the COM:
  // what a push towards the stance side has to get over (docs/walking.md).
  // Past width_vx (m/s, a turn's rad/s counting width_per_yaw m/s) it
  // narrows by width_fade per m/s (the wider stance rocks further at speed
  // and turns badly).
  // Below width_from (m/s forward) none: it ramps in by width_fade per m/s
  // above it (the attacker's dribble, 0.12 m/s, and its approach slowing
  // down at the ball stay narrow: wide, a foot lands on the ball).
  // The width comes and goes through the steps (the swing leg lands out by
  // it, the stance leg holds its own): at width_rate (rad/s) while
  // stepping, held while standing, so a sole on the ground never slides.
  Real width = Real(0.15);
  Real width_vx = Real(0.3), width_fade = Real(6.67), width_per_yaw = Real(0.6);  // m/s, per m/s, m/s per rad/s
  Real width_from = Real(0.13);  // m/s
  Real width_rate = Real(0.15);  // rad/s
  // Beyond the thesis: the lateral catch (docs/walking.md). A trunk whose
  // roll catch_lead s ahead (roll + catch_lead x its rate) is past
  // catch_tilt (rad; walking sideways plus the side step's angle: the
  // walk's own rocking stays below it) is pushed. Towards the stance side
  // the swing foot comes straight down (no clearance: 8.3.1's shortened
  // swing leg bounds the frontal fall) and its strike ends the step at any
  // phase; the next swing leg, on the side the body goes, steps out by
  // catch_step (rad of leg roll). Towards the swing side that foot lands
  // out by catch_step and its strike ends the step. catch_tilt 0 = off.
  // The delayed heel strike (thesis 8.3.1): the sync's wait is up (phase
  // 1, max_wait on) but the swing sole is not down and the roll ahead is
  // past catch_delay towards the stance side: the COM has not swung back (a
  // push towards the stance foot), and exchanging the legs now lifts the
  // foot that carries the robot. Caught the same way (towards the stance
  // side), and while so caught and still rolled past catch_delay the step
  // waits for the strike, up to catch_wait (s) past its end. catch_delay 0
  // = off (with catch_wait 0 the engine before it).
  Real catch_tilt = Real(0.22);
  Real catch_lead = Real(0.08);  // s
  Real catch_step = Real(0.3);   // rad
  Real catch_delay = Real(0.1);  // rad
  Real catch_wait = Real(0.3);   // s
  bool frontal_limit = true;
  Real frontal_gain = Real(1.551);    // rad of clearance per rad of peak-to-peak
  Real frontal_smoothing = Real(0.3);
  Real clearance_min = Real(0.341), clearance_max = Real(0.486);
  LegGeometry geometry = kFumanoid2009Leg;
};

template <typename Real>
struct WalkInput {
  Real dt = Real(0.01);                // s since the last call
  bool joints_valid = false;           // every servo below answered
  Real joints[2][kLegServos] = {};     // [Side] present positions (rad), leg_fk_servos order
  Real joints_age = 0;                 // s from the reading to the goals' taking effect
  uint8_t contacts = 0;                // the feet board: bit 4 x foot + corner (foot 0 left)
  bool imu_valid = false;
  Real trunk_pitch = 0, trunk_roll = 0;  // rad, the IMU board's (forward +, right +)
  Real pitch_rate = 0, roll_rate = 0;    // rad/s, its gyros
};

template <typename Real>
struct WalkOutput {
  Real joints[2][kLegServos];  // [Side] goals (rad)
  Real shoulder_pitch[2];      // [Side] the arms swing against the legs (+ = arm back)
};

// What the engine did in its last step, for logs and figures.
template <typename Real>
struct WalkState {
  Real phase;
  Side stance;
  Real theta_s, theta_ref, beta;  // measured (predicted) and reference stance angles
  Real ankle_offset, stance_change, swing_landing, clearance;
  Real vx, vy, vyaw, gate;
  Real sag_deviation, sag_level;  // the sagittal catch's trigger: the pitch ahead less the course, its level
  uint32_t steps;
  uint16_t sag_catches, side_catches;  // the catches taken (the sagittal and the lateral), wrapping
};

template <typename Real>
class WalkEngine {
 public:
  // The sagittal catch's learned course of the pitch over a step: bins of
  // the phase, and the steps of a walk it is learned over before it arms.
  static constexpr uint8_t kCourseBins = 8;
  static constexpr uint8_t kCourseWarm = 6;
  explicit WalkEngine(const WalkParameters<Real>& p = WalkParameters<Real>());

  // Clamped to the parameters' max_v* as it is set.
  void set_command(const WalkCommand<Real>& c);
  WalkParameters<Real>& parameters() { return p_; }
  const WalkState<Real>& state() const { return state_; }
  // Fig. 7.11's low-passed energy error (rad^2/s^2), for logs; updated only
  // with step_energy.
  Real energy_error() const { return energy_.filtered; }
  void step(const WalkInput<Real>& in, WalkOutput<Real>& out);

 private:
  void take_rates(Real dt);
  void ramp_command(Real dt);
  void measure(const WalkInput<Real>& in);
  void sample_leg(uint8_t s, const WalkInput<Real>& in);
  void exchange_legs(const WalkInput<Real>& in);
  // What both legs' patterns share at this phase: computed once a cycle.
  struct PhaseTerms {
    Real s, rest_s, bump, swing_s, rest_swing_s, lift, ramp_in;  // the phase's courses (leg_pattern); rest = 1 - it
    Real roll_step, yaw_step, crouch, lean, shift;  // shift: the lateral COM shift's leg roll now
    Real width;                                     // the left leg's roll out (the right's is -)
    // The controllers' (control()).
    Real stance_foot_pitch, stance_foot_roll, stance_shortening;  // rad on the stance leg
    Real landing, side_step, clearance;                           // rad for the swing leg
    Real hold;  // the sagittal catch: the stance leg's share of the measured stance angle
  };
  void phase_terms(PhaseTerms& t);
  void control(PhaseTerms& t);
  void leg_pattern(Side side, const PhaseTerms& t);

  WalkParameters<Real> p_;
  WalkCommand<Real> command_;
  WalkState<Real> state_;
  Real v_[3];          // ramped vx, vy, vyaw
  Real gate_;          // stepping amplitude 0..1
  Real crouched_;      // 0 standing straight .. 1 at the crouch
  Real waited_;        // s at phase 1 waiting for the strike
  Real swing_phase_;   // the swing's own phase: the step's, but hurried by the sagittal catch (sag_hurry)
  uint8_t last_corners_;  // swing sole corners down in the last reading
  uint8_t pushed_;        // steps left of the push reflex (push_tilt), in last_corners_'s padding
  uint8_t caught_;        // the lateral catch's flags (kCatch*), in the same padding
  uint8_t sag_;           // the sagittal catch: steps left (low bits), kSagLifted
  uint8_t course_steps_;  // the steps of this walk the course has been learned over (to 255)
  Real leg_length_;    // m, hip to ankle at the crouch
  Real inverse_length_;  // 1 / m
  Real inverse_omega_;   // s, 1 / omega_0 = sqrt(l / g): the capture point's time constant
  Real tilt_[2];       // the last trunk pitch and roll from the IMU (rad)
  // The walk's own pitch ahead (pitch - lean + sag_lead x rate) at each
  // phase bin: its mean and its mean absolute deviation (the sagittal
  // catch's trigger; 64 bytes in Fix16).
  Real course_[kCourseBins], spread_[kCourseBins];
  Real rate_[2];       // and its rates (rad/s)
  Real theta_rate_;    // rad/s, the stance angle's (the predictor's slope)
  Real ref_rate_;      // rad/s, the reference's: 2 A / T
  Real length_slope_;  // m of leg length per rad of shortening (negative)
  Real shortening_per_m_;  // its inverse
  StanceKinematics<Real> stance_kin_;  // the stance angle's constants at the crouch
  // The step's half angle A and sideways angle b (atan2) for the ramped
  // speeds they were last taken for: taken again only when these change.
  Real angle_for_[3], a_, b_;
  Real width_now_;     // rad, `width` at this speed and turn
  Real width_legs_;    // rad, the width the legs step to: towards width_now_ at width_rate
  Real width_for_[2];  // the vx and vyaw it was taken for
  // 1 / dt, 1 / T, 1 / swing_end, the phase's step dt / T and the crouch's
  // and the gate's ramp steps, taken again only when dt, T, swing_end,
  // crouch_time or start_time change.
  Real phase_for_[5], per_dt_, per_period_, per_swing_end_, phase_step_, crouch_step_, gate_step_;
  // sin(pi phase) and sin(pi phase / swing_end), the pattern's bumps, turned
  // on by a fixed angle a cycle rather than taken anew (a sine is 1,700
  // cycles on the ATmega128, a turn 4 multiplies).
  struct Turning {
    Real sin, cos, step_sin, step_cos;
    void set_step(Real angle) {
      step_sin = km::sin(angle);
      step_cos = km::cos(angle);
    }
    void start() { sin = 0, cos = 1; }
    void stop() { sin = 0, cos = -1; }  // at pi
    void advance() {
      const Real s = sin * step_cos + cos * step_sin;
      cos = cos * step_cos - sin * step_sin;
      sin = s;
    }
  };
  Turning bump_, lift_;
  LegPik<Real> from_[2], last_[2];
  LinearPredictor<Real> sagittal_[2], frontal_[2];
  FrontalEnergyLimiter<Real> frontal_limiter_;
  EnergyStepControl<Real> energy_;  // fig. 7.11's filter: one Real
};

}  // namespace walk

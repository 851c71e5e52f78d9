// The stance angle the controllers feed back on (thesis 7.5, fig. 7.7):
// back-calculated from the joint positions read over the bus by a partial
// forward kinematics, with a linear predictor for the bus delay.
//
// The stance leg's hip point seen from its sole (the sole on the ground, so
// its frame is the world's up to the heading): the sagittal angle theta
// (+ = the hip ahead of the foot, the walker's stance angle of eq. 7.28-7.31
// measured from the vertical) and the frontal angle beta (+ = the hip left
// of the foot, fig. 8.1's angle measured from the vertical). Only the joints
// below the hip move the hip point in the sole frame; the hip's own three
// rotate about it and drop out.
#pragma once
#include "dh.hpp"

namespace walk {

template <typename Real>
struct StanceAngles {
  Real sagittal;  // rad, theta
  Real frontal;   // rad, beta
};

// From one leg's seven servo angles (leg_fk_servos order), in the sole's
// frame: right while the sole is flat on the ground.
template <typename Real>
StanceAngles<Real> stance_angles(Side side, const Real servos[kLegServos], const LegGeometry& g = kFumanoid2009Leg);
// The same line in the pelvis frame turned upright by the trunk's measured
// pitch (forward lean +, about +y) and roll (lean right +, about +x), the
// IMU board's angles: right also while the foot rolls over its edge.
template <typename Real>
StanceAngles<Real> stance_angles_upright(Side side, const Real servos[kLegServos], Real trunk_pitch, Real trunk_roll,
                                         const LegGeometry& g = kFumanoid2009Leg);

// ---- The same angles without the D-H chain: what the engine runs. ----
// The FK above costs 154,500 cycles a leg on the ATmega128 (float, most of
// it sines of the rows' constant offsets), 24x the whole 1 ms budget. The
// stance angle needs only the direction of one line, and PIK (thesis 6.1,
// pik.hpp) gives it from sums of the joint angles: the hip-to-ankle line
// lies at PIK's leg pitch and leg roll (exactly so in the frontal plane; in
// the sagittal plane off by a small angle because the thigh, 111 mm, is
// longer than the shank, 96), and the 35 mm from the ankle to the sole adds
// a share w = h / (L + h) of the sole's own angle. To first order in the
// angles, with the second-order terms that reach a few mrad at the walk's
// angles (the sole's roll on the sagittal angle, the trunk's pitch on the
// frontal one, the hip yaw turning the two into each other), within 7 mrad
// of the FK over the walk's range (tests/unit/walk_engine_test.cpp) in some
// 20 operations and no sine: the constants below are taken once per crouch.
template <typename Real>
struct StanceKinematics {
  Real shortening;   // rad: the crouch they are expanded about
  Real line_offset;  // rad: the hip-ankle line's angle off PIK's leg pitch at that crouch
  Real line_slope;   // rad of that per rad of shortening
  Real knee_split;   // rad of the line per rad of (upper knee - lower knee) / 2
  Real sole_share;   // w = h / (L + h)
  Real sole_cubic;   // the u^3 term of atan2(L sin u, L cos u + h) - (1 - w) u
  Real line_share;   // 1 - w
  // The above folded for the servo angles: the hip-to-ankle line's angle
  // less the sole's, u = u0 + upper_knee x upper + lower_knee x lower -
  // ankle pitch (the hip pitch cancels).
  Real u0, upper_knee, lower_knee;
};
template <typename Real>
StanceKinematics<Real> stance_kinematics(Real crouch, const LegGeometry& g = kFumanoid2009Leg);
// stance_angles (in the sole's frame) and stance_angles_upright (by the
// trunk's tilt) through PIK; either side (the hip point is the chain's
// origin, so the hip offset drops out).
template <typename Real>
StanceAngles<Real> stance_angles_pik(const Real servos[kLegServos], const StanceKinematics<Real>& k);
template <typename Real>
StanceAngles<Real> stance_angles_pik_upright(const Real servos[kLegServos], Real trunk_pitch, Real trunk_roll,
                                             const StanceKinematics<Real>& k);

// Extrapolates a sampled signal along the line through its last two
// samples: the value `ahead` seconds after the last one (the age of a
// reading that crossed the bus). Before two samples it holds the last.
template <typename Real>
struct LinearPredictor {
  Real last = 0, previous = 0, interval = 0;
  uint8_t samples = 0;

  void reset() { samples = 0; }
  void add(Real value, Real dt) {
    previous = last;
    last = value;
    interval = dt;
    if (samples < 2) ++samples;
  }
  Real predict(Real ahead) const {
    if (samples < 2 || interval <= 0) return last;
    return last + (last - previous) * (ahead / interval);
  }
  // The same with ahead / interval given (one division for several signals
  // sampled together).
  Real extrapolate(Real intervals) const { return samples < 2 ? last : last + (last - previous) * intervals; }
};

}  // namespace walk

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
};

}  // namespace walk

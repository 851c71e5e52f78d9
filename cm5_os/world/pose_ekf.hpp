// The robot's own pose on the field, for the CM5 (an ATmega128 with 4 KB of
// RAM and no FPU): an extended Kalman filter over (x, y, theta). The
// prediction is the walking engine's step report (odometry in the robot's
// frame); the corrections are bearings to landmarks of known position (goal
// posts, goal centres, poles) and the feet of the perpendiculars to the
// field's straight lines (from the vision grid), each gated by its
// Mahalanobis distance. Float (avr-libc's soft float) and not fixed point:
// a covariance spans 1e-4 to 10 m^2, more than a 16-bit fixed point keeps,
// and an update is some 60 multiplications and one atan2 (about 10,000
// cycles, 0.6 ms at 16 MHz) a few times a second. 40 bytes.
// The thesis's 2009 robots ran a particle filter on a Linux CPU instead;
// host/localization/particle_filter is that one, docs/world_model.md
// compares the two.
#pragma once
#include <stdint.h>
#include "field_map.hpp"

namespace world {

// One step's displacement as the walking engine reports it, in the robot's
// frame at the start of the step.
struct Odometry {
  float dx, dy, dtheta;  // m, m, rad
};

// How much the filter trusts its inputs: odometry's error grows with the
// step; a bearing and a line foot have fixed standard deviations.
struct EkfNoise {
  float odo_translation_fraction;  // sigma of dx, dy per metre walked
  float odo_rotation_fraction;     // sigma of dtheta per radian turned
  float odo_rotation_per_metre;    // sigma of dtheta per metre walked
  float bearing_sigma;             // rad
  float line_sigma;                // m, each coordinate of a line's foot
  float gate;                      // Mahalanobis distance^2 beyond which a measurement is rejected
  uint8_t lost_after;              // rejections (net of two acceptances each) before the pose
                                   // is given up; then the covariance is widened and the next
                                   // 3 x lost_after measurements pass ungated (the first ones
                                   // would otherwise shrink it around a wrong heading and lock
                                   // the rest out). Net, not in a row: a wrong pose still fits
                                   // some landmarks.
};
EkfNoise default_ekf_noise();

struct PoseEkf {
  Pose2 mean;
  float cov[6];  // symmetric 3x3, upper triangle: xx xy xt yy yt tt
  uint8_t doubt;         // +2 a rejection, -1 an acceptance: lost at 2 x lost_after
  uint8_t ungated_left;  // after giving the pose up: measurements taken without the gate
  uint16_t accepted, rejected;
};

void ekf_reset(PoseEkf& ekf, const Pose2& pose, float sigma_xy, float sigma_theta);
void ekf_predict(PoseEkf& ekf, const Odometry& step, const EkfNoise& noise);
// A landmark seen at `bearing` (robot frame). False if gated out.
bool ekf_update_bearing(PoseEkf& ekf, const Point2& landmark, float bearing, const EkfNoise& noise);
// A straight line seen with the foot of the perpendicular from the robot at
// `foot` (robot frame), matched to the field line it fits best. False if no
// line fits within the gate.
bool ekf_update_line(PoseEkf& ekf, const Point2& foot, const EkfNoise& noise);

// The expected measurements, shared with the particle filter and the tests.
float expected_bearing(const Pose2& pose, const Point2& landmark);
// The foot of the perpendicular from the pose to a field line, robot frame;
// false when the foot lies beyond the line's ends (with a margin).
bool expected_line_foot(const Pose2& pose, const FieldLine& line, Point2& foot);

}  // namespace world

// The built-in static motions as keyframes in flash. The poses are written
// as a few joint angles (degrees from the straight stance, sagittal angles
// per leg, the knee split over the 2009 robot's two knee servos) and turned
// into goal positions at compile time. The angles are the robot's joint
// angles as the walk and host/world/robot_model count them: hip pitch
// negative swings the thigh forward, the knee bends positive (0..130),
// ankle pitch negative with a bent knee keeps the foot flat (the crouch:
// hip -a, knees +2a, ankle -a); hip roll positive with ankle roll negative
// moves the hips over the right foot. Arms: shoulder pitch negative forward,
// roll outwards positive on the left. The knee is split over the two knee
// servos (each -5..130), so it bends up to 260 in all: the legs fold flat. (tests/unit/keyframe_range_test.cpp
// keeps every goal inside its joint's range.) They are starting points in the
// shape the thesis describes, not yet tuned on the ODE robot or a real one:
// record real ones with keyframe_record (docs/csbp.md).
#include "ids.hpp"
#include "keyframe.hpp"
#include "mcu/hal/system.hpp"

namespace csbp {

namespace {

struct Leg {
  int16_t roll, pitch, knee, ankle_pitch, ankle_roll;  // degrees
};
struct Arms {
  int16_t right_pitch, right_roll, left_pitch, left_roll;
  int16_t elbows = 0;  // both; negative bends the forearm forward
};

constexpr uint16_t goal_of(int16_t degrees) { return static_cast<uint16_t>(512 + degrees * 1023 / 300); }

constexpr void put_leg(Keyframe& k, uint8_t first, const Leg& leg) {
  k.goal[first + 0] = goal_of(0);  // hip yaw
  k.goal[first + 1] = goal_of(leg.roll);
  k.goal[first + 2] = goal_of(leg.pitch);
  k.goal[first + 3] = goal_of(static_cast<int16_t>(leg.knee / 2));
  k.goal[first + 4] = goal_of(static_cast<int16_t>(leg.knee - leg.knee / 2));
  k.goal[first + 5] = goal_of(leg.ankle_pitch);
  k.goal[first + 6] = goal_of(leg.ankle_roll);
}

constexpr Keyframe pose(uint16_t ms, Leg right, Leg left, Arms arms) {
  Keyframe k{ms, {}};
  put_leg(k, 0, right);
  put_leg(k, 7, left);
  k.goal[14] = goal_of(arms.right_pitch);
  k.goal[15] = goal_of(arms.right_roll);
  k.goal[16] = goal_of(arms.elbows);
  k.goal[17] = goal_of(arms.left_pitch);
  k.goal[18] = goal_of(arms.left_roll);
  k.goal[19] = goal_of(arms.elbows);
  k.goal[20] = kKeepJoint;  // the head keeps tracking
  k.goal[21] = kKeepJoint;
  return k;
}

constexpr Leg kStraight{0, 0, 0, 0, 0};
constexpr Leg kCrouch{0, -20, 40, -20, 0};
constexpr Arms kArmsDown{0, 0, 0, 0};

// Kick with the left leg: weight onto the right foot, lift, draw back,
// swing through, put down (the mirror for the right).
const Keyframe kKickLeft[] MCU_FLASH = {
    pose(300, Leg{8, -20, 40, -20, -8}, Leg{8, -20, 40, -20, -8}, kArmsDown),
    pose(300, Leg{10, -20, 40, -20, -10}, Leg{10, -35, 70, -35, -10}, kArmsDown),
    pose(250, Leg{10, -20, 40, -20, -10}, Leg{10, -10, 80, -45, -10}, Arms{-20, 0, 20, 0}),
    pose(120, Leg{10, -20, 40, -20, -10}, Leg{10, -50, 10, 10, -10}, Arms{20, 0, -20, 0}),
    pose(300, Leg{10, -20, 40, -20, -10}, Leg{10, -35, 70, -35, -10}, kArmsDown),
    pose(400, kCrouch, kCrouch, kArmsDown),
};
const Keyframe kKickRight[] MCU_FLASH = {
    pose(300, Leg{-8, -20, 40, -20, 8}, Leg{-8, -20, 40, -20, 8}, kArmsDown),
    pose(300, Leg{-10, -35, 70, -35, 10}, Leg{-10, -20, 40, -20, 10}, kArmsDown),
    pose(250, Leg{-10, -10, 80, -45, 10}, Leg{-10, -20, 40, -20, 10}, Arms{20, 0, -20, 0}),
    pose(120, Leg{-10, -50, 10, 10, 10}, Leg{-10, -20, 40, -20, 10}, Arms{-20, 0, 20, 0}),
    pose(300, Leg{-10, -35, 70, -35, 10}, Leg{-10, -20, 40, -20, 10}, kArmsDown),
    pose(400, kCrouch, kCrouch, kArmsDown),
};
// From the belly (tuned on the ODE robot, robot_sim --lying front): the
// arms are too weak to push the chest up, so the robot goes over its head
// onto its back: the hips bend with the legs straight and lift the pelvis
// over the head and hands, the arms reach over the head, and it lands
// sitting and then lying on its back; the back stand-up follows (the role
// tries again by the posture).
const Keyframe kStandUpFront[] MCU_FLASH = {
    pose(500, Leg{0, 0, 0, -29, 0}, Leg{0, 0, 0, -29, 0}, Arms{-18, 0, -18, 0, 10}),
    pose(825, Leg{0, -70, 0, -26, 0}, Leg{0, -70, 0, -26, 0}, Arms{-60, 0, -60, 0, 9}),
    pose(800, Leg{0, -119, 0, -16, 0}, Leg{0, -119, 0, -16, 0}, Arms{-149, 0, -149, 0, 10}),
    pose(469, Leg{0, -120, 60, -37, 0}, Leg{0, -120, 60, -37, 0}, Arms{-90, 0, -90, 0}),
    pose(584, Leg{0, -120, 32, -90, 0}, Leg{0, -120, 32, -90, 0}, Arms{-60, 0, -60, 0}),
    pose(800, kCrouch, kCrouch, kArmsDown),
};
// From the back (tuned on the ODE robot, robot_sim --lying back): the hips
// bend with the legs straight, whose weight holds them down, and the trunk
// sits up; leaning forward, the legs fold flat (both knee servos) and tip
// the robot back; the splayed legs and the forearms swung up rock it
// forward onto the feet, folded under the hips, and it rises leaning
// forward, arms out in front, into the walk's crouch.
const Keyframe kStandUpBack[] MCU_FLASH = {
    pose(700, Leg{0, -90, 0, 0, 0}, Leg{0, -90, 0, 0, 0}, Arms{-90, 0, -90, 0}),
    pose(400, Leg{0, -120, 0, 0, 0}, Leg{0, -120, 0, 0, 0}, Arms{-120, 0, -120, 0}),
    pose(313, Leg{0, -115, 255, -90, 0}, Leg{0, -115, 255, -90, 0}, Arms{-81, 0, -81, 0, 10}),
    pose(497, Leg{-41, -120, 83, -90, 0}, Leg{41, -120, 83, -90, 0}, Arms{-104, 0, -104, 0, -108}),
    pose(382, Leg{0, -76, 198, -46, 0}, Leg{0, -76, 198, -46, 0}, Arms{-54, 0, -54, 0, 10}),
    pose(296, Leg{0, -80, 131, -50, 0}, Leg{0, -80, 131, -50, 0}, Arms{-90, 0, -90, 0}),
    pose(500, Leg{0, -60, 100, -40, 0}, Leg{0, -60, 100, -40, 0}, Arms{-60, 0, -60, 0}),
    pose(700, Leg{0, -35, 60, -25, 0}, Leg{0, -35, 60, -25, 0}, kArmsDown),
};
// From lying on the right side onto the back: the right arm, under the
// body, swings out (roll) and pushes the ground in front of the chest while
// the left swings back and the hips stretch, the legs behind; the trunk
// tips over its back edge. Then straight, lying on the back (the back
// stand-up's start).
const Keyframe kRollOverRight[] MCU_FLASH = {
    pose(300, Leg{0, 20, 0, 0, 0}, Leg{0, 20, 0, 0, 0}, Arms{-30, 0, 90, 0}),
    pose(500, Leg{0, 40, 0, 0, 0}, Leg{0, 40, 0, 0, 0}, Arms{-30, -90, 120, 0}),
    pose(400, Leg{0, 40, 0, 0, 0}, Leg{0, 40, 0, 0, 0}, Arms{-40, -90, 40, 0}),
    pose(400, Leg{0, 10, 0, 0, 0}, Leg{0, 10, 0, 0, 0}, Arms{-40, -90, 0, 0}),
    pose(400, kStraight, kStraight, kArmsDown),
};
const Keyframe kRollOverLeft[] MCU_FLASH = {
    pose(300, Leg{0, 20, 0, 0, 0}, Leg{0, 20, 0, 0, 0}, Arms{90, 0, -30, 0}),
    pose(500, Leg{0, 40, 0, 0, 0}, Leg{0, 40, 0, 0, 0}, Arms{120, 0, -30, 90}),
    pose(400, Leg{0, 40, 0, 0, 0}, Leg{0, 40, 0, 0, 0}, Arms{40, 0, -40, 90}),
    pose(400, Leg{0, 10, 0, 0, 0}, Leg{0, 10, 0, 0, 0}, Arms{0, 0, -40, 90}),
    pose(400, kStraight, kStraight, kArmsDown),
};
// The keeper falls sideways with the arms out, to cover the goal.
const Keyframe kDiveLeft[] MCU_FLASH = {
    pose(150, Leg{-20, -20, 40, -20, 20}, Leg{-20, -20, 40, -20, 20}, Arms{0, 0, 0, 80}),
    pose(300, Leg{-30, -10, 10, 0, 10}, Leg{-40, -10, 10, 0, 10}, Arms{-90, 0, -90, 90}),
    pose(500, Leg{-30, -10, 10, 0, 10}, Leg{-40, -10, 10, 0, 10}, Arms{-90, 0, -90, 90}),
};
const Keyframe kDiveRight[] MCU_FLASH = {
    pose(150, Leg{20, -20, 40, -20, -20}, Leg{20, -20, 40, -20, -20}, Arms{0, -80, 0, 0}),
    pose(300, Leg{40, -10, 10, 0, -10}, Leg{30, -10, 10, 0, -10}, Arms{-90, -90, -90, 0}),
    pose(500, Leg{40, -10, 10, 0, -10}, Leg{30, -10, 10, 0, -10}, Arms{-90, -90, -90, 0}),
};

template <uint8_t N>
constexpr Clip clip(const Keyframe (&frames)[N]) {
  return Clip{frames, N};
}

}  // namespace

Clip motion_clip(uint8_t motion) {
  switch (motion) {
    case kMotionKickLeft: return clip(kKickLeft);
    case kMotionKickRight: return clip(kKickRight);
    case kMotionStandUpFront: return clip(kStandUpFront);
    case kMotionStandUpBack: return clip(kStandUpBack);
    case kMotionDiveLeft: return clip(kDiveLeft);
    case kMotionDiveRight: return clip(kDiveRight);
    case kMotionRollOverLeft: return clip(kRollOverLeft);
    case kMotionRollOverRight: return clip(kRollOverRight);
    default: return Clip{nullptr, 0};
  }
}

}  // namespace csbp

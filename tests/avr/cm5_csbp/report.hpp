// What the CSBP image (tests/avr/cm5_csbp/main.cpp) leaves in RAM for
// tests/simavr/cm5_csbp_simavr_test.cpp: the symbol cm5_csbp. No padding
// on the AVR or on x86-64 (every field a byte, or 16-bit at an even offset).
#pragma once
#include <stdint.h>

enum Cm5CsbpStack : uint8_t { kStackMotion, kStackBehaviour, kStackRole, kStackStrategy, kStackFeeder, kStackCount };

struct Cm5CsbpReport {
  // Cycles of one call each (Timer1 at clk/8, so to 8 cycles), measured in
  // main() before the threads start.
  uint32_t ekf_predict_cycles;
  uint32_t ekf_bearing_cycles;
  uint32_t ekf_line_cycles;       // a line foot matched against the 11 lines
  uint32_t find_objects_cycles;   // 6 regions: a pole, a goal in two parts, the ball
  uint32_t status_packet_cycles;  // station_status: a status packet built
  uint16_t stack_used[kStackCount];
  uint16_t stack_size[kStackCount];
  uint16_t kick_progress_at_fall;
  uint16_t now_ms_low;
  // The fall scenario's milestones, in order.
  uint8_t kick_started;          // the Kick behaviour and a kick motion ran
  uint8_t kick_failed_fell;      // Kick failed with Reason::kFell
  uint8_t stand_up_started;      // the front stand-up motion ran
  uint8_t recovered;             // the role stood the robot up (falls == 1, not recovering)
  uint8_t kicked_after;          // a kick motion succeeded after the recovery
  uint8_t threads_ok;
  uint8_t overflows;             // os_stack_overflows
  uint8_t percept_pole_seen;     // the measured find_objects found the YBY pole
  // The layers' active scenarios at the last feed (for a failure's message).
  uint8_t role, behaviour, motion, motion_outcome;
  int16_t pose_x_mm, ball_x_mm;  // robot frame for the ball
  uint8_t ball_known, posture;
};

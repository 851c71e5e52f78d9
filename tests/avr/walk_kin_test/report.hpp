// What the kinematics' test image (main.cpp) leaves in RAM for
// tests/simavr/walk_kin_simavr_test.cpp and host/bench/bench_kinematics_avr.cpp:
// the symbol walk_kin_test. The cases are here too, so the host computes the
// double reference of the very inputs the AVR had. Laid out without padding
// on the AVR and on x86-64 alike (4-byte members after the two bytes of
// flags are at offsets the host reads with offsetof).
#pragma once
#include <stdint.h>

namespace walk_kin_test {

constexpr uint8_t kCases = 8;
constexpr uint8_t kJoints = 6;
// Joint angles in 1/1024 rad, so they are exact in Q3.28, float and double
// alike (dh.hpp's order: hip yaw, roll, pitch, knee, ankle pitch, roll):
// the walking crouch (-0.4, 0.8, -0.4) and steps around it, a deep knee, a
// nearly straight leg, both sides (even cases left, odd right).
constexpr int16_t kCaseJoints[kCases][kJoints] = {
    {0, 0, -410, 819, -410, 0},     {102, -61, -512, 1024, -307, 41},
    {-307, 205, -205, 410, -205, -154}, {410, -102, -819, 1638, -614, 102},
    {-154, 41, -102, 205, -102, -41},  {0, 0, -1024, 2048, -1024, 0},
    {256, 256, 102, 51, -154, -256},   {-410, -205, -614, 1229, -410, 205},
};

// The figures per case, in the order main.cpp measures them.
enum Figure : uint8_t {
  kFkFixed,
  kPieperFixed,
  kPikFixed,  // pik_to_joints + joints_to_pik
  kFkFloat,
  kPieperFloat,
  kPikFloat,
  kFigures
};

// One call of each primitive, for the docs' cost breakdown.
enum Primitive : uint8_t {
  kMulFixed,
  kSinFixed,
  kAtan2Fixed,
  kSqrtFixed,
  kFromDouble,  // Fixed(double) at run time (through avr-libc's float)
  kMulFloat,
  kSinFloat,
  kAtan2Float,
  kSqrtFloat,
  kPrimitives
};

struct Report {
  uint8_t done;
  uint8_t cases_ok;                       // Pieper returned kOk in both formats
  uint16_t pad;
  uint32_t cycles[kCases][kFigures];      // Timer1 at 16 MHz, the timing overhead taken off
  int32_t fixed_joints[kCases][kJoints];  // Pieper's answer, Q3.28 raw
  float float_joints[kCases][kJoints];    // Pieper's answer in float
  int32_t fixed_sole[kCases][3];          // FK's sole position, Q3.28 raw (m)
  uint32_t primitive_cycles[kPrimitives];
};

}  // namespace walk_kin_test

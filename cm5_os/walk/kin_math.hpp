// The few math functions the kinematics needs, overloaded for float and
// double so one template serves both: float on the ATmega128 (avr-libc's
// double is 32 bit anyway), double on the host where the tests compare with
// Eigen at 1e-9 m, walk::Fixed (fixed.hpp, Q3.28) for the ATmega128
// without float, and walk::Fix16 (fix16.hpp, Q15.16) for the walking
// engine's cycle there. Freestanding: <math.h> only, no <cmath>.
#pragma once
#include <math.h>

#include "fix16.hpp"  // km:: for Fix16, declared before the templates use it
#include "fixed.hpp"  // km:: for Fixed, likewise

namespace walk {
namespace km {

inline float sin(float x) { return ::sinf(x); }
inline float cos(float x) { return ::cosf(x); }
inline float atan2(float y, float x) { return ::atan2f(y, x); }
inline float sqrt(float x) { return ::sqrtf(x); }
inline float acos(float x) { return ::acosf(x); }
inline float fabs(float x) { return ::fabsf(x); }
inline double sin(double x) { return ::sin(x); }
inline double cos(double x) { return ::cos(x); }
inline double atan2(double y, double x) { return ::atan2(y, x); }
inline double sqrt(double x) { return ::sqrt(x); }
inline double acos(double x) { return ::acos(x); }
inline double fabs(double x) { return ::fabs(x); }

template <typename Real>
inline Real clamp(Real x, Real lo, Real hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

}  // namespace km
}  // namespace walk

// The walk controllers of thesis 7.5 and 8.3.2 (the "Controller" block of
// fig. 7.7), each a small pure rule on the stance angle; walk_engine.hpp
// applies them, each switchable.
#pragma once
#include <math.h>
#include <stdint.h>

#include "fix16.hpp"  // sigmoid(Fix16): the table

namespace walk {

namespace detail {
inline float exp_of(float x) { return ::expf(x); }
inline double exp_of(double x) { return ::exp(x); }
}  // namespace detail

// Eq. 7.30 (for Fix16 by a table: fix16.hpp).
template <typename Real>
Real sigmoid(Real t) {
  return Real(1) / (Real(1) + detail::exp_of(-t));
}

// 7.5.1 foot-ground contact synchronisation: a step ends early when the
// swing foot strikes the ground after `min_phase`, and a step whose time is
// up waits for the strike (at most `max_wait` s). Open loop: at phase 1.
template <typename Real>
struct ContactSync {
  Real min_phase;
  Real max_wait;  // s
};
template <typename Real>
bool step_ends(bool synchronised, const ContactSync<Real>& s, Real phase, Real waited, bool swing_contact) {
  if (!synchronised) return phase >= Real(1);
  if (phase >= s.min_phase && swing_contact) return true;
  return phase >= Real(1) && waited >= s.max_wait;
}

// Eq. 7.28: the stance ankle's torque, tau_s = k_p (theta_ref - theta_s).
template <typename Real>
Real ankle_torque(Real kp, Real theta_ref, Real theta_s) {
  return kp * (theta_ref - theta_s);
}

// Eq. 7.29, alpha = pi - 2 theta_s: the swing leg lands symmetric to the
// stance leg. With angles from the vertical (theta_s here is the thesis's
// pi/2 - theta_s) that is the swing leg at -theta_s. `gain` blends from the
// pattern's own landing angle (0) to the full rule (1).
template <typename Real>
Real symmetric_swing_angle(Real gain, Real nominal_landing, Real theta_s, Real theta_ref) {
  return nominal_landing - gain * (theta_s - theta_ref);
}

// 7.5.3's first variant (fig. 7.11): the energy of the inverted-pendulum
// stance from the stance angle and its rate, eqs. 7.11-7.12 with a stance
// leg of constant length (l' = 0) and the angle from the vertical,
// E / (m l^2) = 1/2 theta_s'^2 + (g / l) cos theta_s, the cosine to second
// order (|theta_s| < 0.35 rad: within 6e-4 of its own change) and its
// constant g / l dropped: 1/2 (theta_s'^2 - omega_0^2 theta_s^2) in
// rad^2/s^2 with omega_0^2 = g / l (the linear inverted pendulum's orbital
// energy). No cosine, three products: cheap on the ATmega128.
template <typename Real>
Real pendulum_energy(Real omega2, Real theta, Real rate) {
  return (rate * rate - omega2 * theta * theta) * Real(0.5);
}

// Fig. 7.11's controller: the estimated energy's error against the
// reference's (the pattern's own stance angle and rate at this phase),
// low-passed to the "average energy level" (`smoothing` per call, in
// (0, 1]), sets the step: more energy than the reference lands the swing
// leg further out (a longer step, a larger opening angle alpha and so a
// larger heel-strike loss, eq. 7.7: E_k+ = E_k- cos^2 alpha), less energy a
// shorter step that keeps more of it. The landing's change in rad (negative
// = further forward, as eq. 7.29's), `gain` rad per rad^2/s^2, at most
// `most` either way.
template <typename Real>
struct EnergyStepControl {
  Real filtered = 0;  // the low-passed energy error (rad^2/s^2)

  void sample(Real energy, Real reference, Real smoothing) { filtered += smoothing * ((energy - reference) - filtered); }
  Real landing_change(Real gain, Real most) const {
    const Real d = gain * filtered;
    return d > most ? -most : (d < -most ? most : -d);
  }
};

// Eq. 7.31: l_s = l_0 + K_e (theta_s - theta_ref) (1 - sig(K_theta theta_s)),
// returned as the change l_s - l_0 (m). The sigmoid confines the change to
// the first half of the stance, before the walker passes the vertical.
template <typename Real>
Real stance_length_change(Real ke, Real ktheta, Real theta_s, Real theta_ref) {
  return ke * (theta_s - theta_ref) * (Real(1) - sigmoid(ktheta * theta_s));
}

// 8.3.2 frontal energy limiting: the peak-to-peak frontal stance angle of
// each gait cycle, low-passed, sets the foot clearance in proportion (the
// shortened swing foot limits the smallest stance angle and so the energy
// the next heel strike pumps in, 8.3.1).
template <typename Real>
struct FrontalEnergyLimiter {
  Real low = 0, high = 0;  // this cycle's extremes
  Real filtered = 0;       // the low-passed peak-to-peak
  bool started = false;

  void sample(Real beta) {
    if (!started) {
      low = high = beta;
      started = true;
    }
    if (beta < low) low = beta;
    if (beta > high) high = beta;
  }
  // At the end of a gait cycle; `smoothing` in (0, 1], 1 = no filter.
  void end_cycle(Real smoothing) {
    if (!started) return;
    filtered += smoothing * ((high - low) - filtered);
    started = false;
  }
  Real clearance(Real gain, Real lowest, Real highest) const {
    const Real c = gain * filtered;
    return c < lowest ? lowest : (c > highest ? highest : c);
  }
};

}  // namespace walk

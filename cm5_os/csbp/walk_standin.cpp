#include "walk_standin.hpp"

#include <math.h>

namespace csbp {

namespace {

WalkStandIn& self(void* context) { return *static_cast<WalkStandIn*>(context); }

float approach(float value, float target, float max_change) {
  if (target > value + max_change) return value + max_change;
  if (target < value - max_change) return value - max_change;
  return target;
}

bool moving(const WalkVelocity& v) { return v.vx != 0 || v.vy != 0 || v.vyaw != 0; }

void set_velocity(void* context, const WalkVelocity& velocity) { self(context).commanded = velocity; }

// The velocity changes only at a step's start, as a walk's does.
void control_cycle(void* context, uint16_t dt_ms) {
  WalkStandIn& w = self(context);
  if (w.phase_ms == 0) {
    w.current.vx = approach(w.current.vx, w.commanded.vx, w.max_dv);
    w.current.vy = approach(w.current.vy, w.commanded.vy, w.max_dv);
    w.current.vyaw = approach(w.current.vyaw, w.commanded.vyaw, 2 * w.max_dv);
    if (!moving(w.current)) return;  // standing: no step starts
  }
  const float dt = dt_ms * 0.001f;
  // Integrate in the frame of the step's start.
  const float c = cosf(w.step.dtheta), s = sinf(w.step.dtheta);
  w.step.dx += (w.current.vx * c - w.current.vy * s) * dt;
  w.step.dy += (w.current.vx * s + w.current.vy * c) * dt;
  w.step.dtheta += w.current.vyaw * dt;
  w.phase_ms = static_cast<uint16_t>(w.phase_ms + dt_ms);
  if (w.phase_ms < w.step_ms) return;
  w.done = w.step;
  w.done_ready = true;
  w.step = world::Odometry{0, 0, 0};
  w.phase_ms = 0;
  ++w.steps;
}

bool is_standing(void* context) {
  const WalkStandIn& w = self(context);
  return w.phase_ms == 0 && !moving(w.current) && !moving(w.commanded);
}

bool take_step(void* context, world::Odometry& step) {
  WalkStandIn& w = self(context);
  if (!w.done_ready) return false;
  step = w.done;
  w.done_ready = false;
  return true;
}

}  // namespace

void standin_init(WalkStandIn& walk) {
  walk = WalkStandIn{};
  walk.step_ms = 250;
  walk.max_dv = 0.05f;
}

WalkInterface standin_interface(WalkStandIn& walk) {
  return WalkInterface{&walk, set_velocity, control_cycle, is_standing, take_step, nullptr};  // no feet: the hips' width
}

}  // namespace csbp

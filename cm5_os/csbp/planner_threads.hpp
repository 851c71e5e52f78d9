// The CSBP engines on cm5_os threads (thesis 4.2.4: "Using
// multi-threading, the active scenario of each level is assigned to a
// thread to facilitate uninterrupted execution of it"): one thread a layer,
// each stepping its engine every period and sleeping between, the lower
// layers at the higher priorities. Every step holds the world model's
// mutex (the vision, the team messages and the engines share it).
#pragma once
#include <stdint.h>
#include "cm5_os/os/mutex.hpp"
#include "cm5_os/os/scheduler.hpp"
#include "planner.hpp"

namespace csbp {

// What a layer's thread needs: its step function and layer, its period.
struct LayerThread {
  void (*step)(void* layer, uint32_t now_ms);
  void* layer;
  uint16_t period_ms;
  os::Mutex* world_mutex;
};

// Owned by the caller (one a CM5: the host runs several in one process).
struct PlannerThreads {
  LayerThread layers[4];
  os::ThreadId motion, behaviour, role, strategy;
};

// Stacks measured in simavr (tests/simavr/cm5_csbp_simavr_test.cpp) with
// the preemption reserve on top; docs/csbp.md has the figures.
constexpr uint16_t kMotionStackBytes = 256;
constexpr uint16_t kBehaviourStackBytes = 320;
constexpr uint16_t kRoleStackBytes = 160;
constexpr uint16_t kStrategyStackBytes = 192;

// Creates the four threads (call before os::start); false if the table or
// the stack pool is full.
bool planner_start_threads(Planner& planner, os::Mutex& world_mutex, PlannerThreads& threads);

}  // namespace csbp

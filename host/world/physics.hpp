// The rigid-body world: ODE (libode, double precision) with the ground, the
// contacts and the contact sensors. One instance per simulated world; the
// robot (robot.hpp) and the field (field.hpp) add their bodies to it.
//
// Contacts are soft, a spring and damper per contact point (carpet and the
// soles' rubber; docs/robot_models.md): ODE's ERP and CFM are computed from
// them and the step, so the contact behaves the same at any step. Friction
// is ODE's pyramid approximation with one coefficient.
//
// Determinism: the world is stepped by dWorldQuickStep, whose only
// randomness (the order of its constraint rows) comes from ODE's global
// generator, seeded here at construction; a process runs its worlds one
// after the other, and each then gives the same trajectory for one seed.
#pragma once
#include <ode/ode.h>
#include <cstdint>
#include <vector>

namespace host {
namespace world {

struct ContactSettings {
  double friction = 0.8;            // rubber soles on kid-size carpet
  double stiffness_n_per_m = 2.0e4; // per contact point
  double damping_n_s_per_m = 150.0;
  int max_points = 4;               // per touching pair
};

// ODE's iterative solver (dWorldQuickStep, successive over-relaxation).
// 10 iterations: against 40, the scripted sequence's trunk tilt differs by
// under 0.3 deg and its joints by under 0.1 deg, at 2.5 times the speed
// (docs/robot_models.md).
struct SolverSettings {
  int iterations = 10;
  double over_relaxation = 1.3;  // ODE's default
};

// Collision classes: a robot does not collide with itself (its geoms are a
// space of their own, never collided within), but with another robot.
enum : unsigned long { kRobotGeoms = 1, kStaticGeoms = 2, kBallGeoms = 4 };

class Physics {
 public:
  static constexpr double kDefaultStep = 5.0e-4;  // s: each of the servos' 2 kHz control ticks

  explicit Physics(uint64_t seed, double step_s = kDefaultStep, ContactSettings contact = {},
                   SolverSettings solver = {});
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }
  dSpaceID robot_space() const { return robot_spaces_.front(); }  // the first robot's geoms go here
  // A space for one more robot's geoms: the first call returns robot_space(),
  // each further one a new space (several robots on one field, each tested
  // against the rest and the other robots, never against itself).
  dSpaceID add_robot_space();
  double step_size() const { return step_; }
  const ContactSettings& contact() const { return contact_; }

  // The ground plane z = 0 (the carpet; the field adds its markings as data).
  void add_ground();
  // Puts `geom` in a collision class (kRobotGeoms ...).
  static void classify(dGeomID geom, unsigned long category);
  // A contact sensor: touched(sensor) says whether `geom` touched anything
  // during the last step.
  int add_sensor(dGeomID geom);
  bool touched(int sensor) const { return touched_[static_cast<std::size_t>(sensor)] != 0; }

  // Collisions, one step of the world, the contacts removed.
  void step();
  uint64_t steps() const { return steps_; }
  std::size_t last_contacts() const { return last_contacts_; }

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);

  double step_;
  ContactSettings contact_;
  double soft_erp_;
  double soft_cfm_;
  dWorldID world_;
  dSpaceID space_;
  std::vector<dSpaceID> robot_spaces_;
  std::size_t robot_spaces_used_ = 0;
  dJointGroupID contacts_;
  std::vector<uint8_t> touched_;
  std::vector<dContact> scratch_;
  uint64_t steps_ = 0;
  std::size_t last_contacts_ = 0;
};

}  // namespace world
}  // namespace host

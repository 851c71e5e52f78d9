#include "physics.hpp"

#include "host/models/dc_motor.hpp"

namespace host {
namespace world {

namespace {

// dInitODE2 once a process, before the first world.
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};
void init_ode() { static OdeLibrary library; }

// A geom's sensor index + 1 in its data pointer; 0: none.
int sensor_of(dGeomID g) { return static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(g))) - 1; }

}  // namespace

Physics::Physics(uint64_t seed, double step_s, ContactSettings contact, SolverSettings solver)
    : step_(step_s), contact_(contact) {
  init_ode();
  dRandSetSeed(static_cast<unsigned long>(seed));
  // ODE's soft contact from a spring k and damper c at step h:
  // ERP = h k / (h k + c), CFM = 1 / (h k + c) (ODE manual, 3.8).
  double hk = step_ * contact_.stiffness_n_per_m;
  soft_erp_ = hk / (hk + contact_.damping_n_s_per_m);
  soft_cfm_ = 1.0 / (hk + contact_.damping_n_s_per_m);
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -models::kGravity);
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-9);
  dWorldSetQuickStepNumIterations(world_, solver.iterations);
  dWorldSetQuickStepW(world_, solver.over_relaxation);
  dWorldSetContactSurfaceLayer(world_, 0.0005);
  // A few dozen geoms: a simple space (all pairs of AABBs) is faster than a
  // hash space here. The robot's geoms are a space of their own, tested only
  // against the rest: it never collides with itself.
  space_ = dSimpleSpaceCreate(nullptr);
  robot_spaces_.push_back(dSimpleSpaceCreate(space_));
  contacts_ = dJointGroupCreate(0);
  scratch_.resize(static_cast<std::size_t>(contact_.max_points));
}

Physics::~Physics() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // and every geom in it
  dWorldDestroy(world_);  // and every body and joint
}

dSpaceID Physics::add_robot_space() {
  if (robot_spaces_used_ == robot_spaces_.size()) robot_spaces_.push_back(dSimpleSpaceCreate(space_));
  return robot_spaces_[robot_spaces_used_++];
}

void Physics::add_ground() { classify(dCreatePlane(space_, 0, 0, 1, 0), kStaticGeoms); }

void Physics::classify(dGeomID geom, unsigned long category) {
  dGeomSetCategoryBits(geom, category);
  unsigned long collides = 0;
  // Robot against robot: only ever between two robots' spaces.
  if (category & kRobotGeoms) collides = kRobotGeoms | kStaticGeoms | kBallGeoms;
  if (category & kStaticGeoms) collides = kRobotGeoms | kBallGeoms;
  if (category & kBallGeoms) collides = kRobotGeoms | kStaticGeoms;
  dGeomSetCollideBits(geom, collides);
}

int Physics::add_sensor(dGeomID geom) {
  touched_.push_back(0);
  int index = static_cast<int>(touched_.size()) - 1;
  dGeomSetData(geom, reinterpret_cast<void*>(static_cast<intptr_t>(index + 1)));
  return index;
}

void Physics::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<Physics*>(data)->collide_pair(a, b); }

void Physics::collide_pair(dGeomID a, dGeomID b) {
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, this, &Physics::near_callback);  // the robot's geoms against the other one
    return;
  }
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  int n = dCollide(a, b, contact_.max_points, &scratch_[0].geom, sizeof(dContact));
  if (n <= 0) return;
  int sa = sensor_of(a), sb = sensor_of(b);
  if (sa >= 0) touched_[static_cast<std::size_t>(sa)] = 1;
  if (sb >= 0) touched_[static_cast<std::size_t>(sb)] = 1;
  for (int i = 0; i < n; ++i) {
    dContact& c = scratch_[static_cast<std::size_t>(i)];
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    c.surface.mu = contact_.friction;
    c.surface.soft_erp = soft_erp_;
    c.surface.soft_cfm = soft_cfm_;
    dJointID j = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(j, ba, bb);
  }
  last_contacts_ += static_cast<std::size_t>(n);
}

void Physics::step() {
  for (uint8_t& t : touched_) t = 0;
  last_contacts_ = 0;
  dSpaceCollide(space_, this, &Physics::near_callback);
  dWorldQuickStep(world_, step_);
  dJointGroupEmpty(contacts_);
  ++steps_;
}

}  // namespace world
}  // namespace host

// How a master on the virtual bus waits for simulated time. Alone, it runs
// the scheduler itself (BusMaster's default); several masters on one
// scheduler (robot_sim --match: a CM5 per robot, each its own bus) wait
// through a shared clock instead (host/sim/turns.hpp), so that each one's
// packets run at the same simulated time as the others'.
#pragma once
#include <functional>
#include "mcu/host/scheduler.hpp"

namespace host {

class MasterClock {
 public:
  virtual ~MasterClock() = default;
  // Runs the simulation until `ready()` holds (checked after each event) or
  // until `deadline` (Scheduler::kNever: none), whichever comes first; at
  // the deadline now() is the deadline, as Scheduler::run_until leaves it.
  virtual void wait(mcu::host::Time deadline, const std::function<bool()>& ready) = 0;
};

}  // namespace host

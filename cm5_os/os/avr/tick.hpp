// The preemption tick: Timer3 compare A at os::kTickHz (os/tick.cpp).
#pragma once

namespace os {
namespace tick {
void start();
}  // namespace tick
}  // namespace os

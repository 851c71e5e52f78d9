// The robot's end of the team messages (thesis 4.2.2): in the game mode it
// broadcasts its status every period_ms; the packets it receives from the
// bridge go into the world model (a team mate's status) or the game state
// (the server's start, stop and configuration). A packet that fails any
// check is counted under its reason and changes nothing.
#pragma once
#include <stdint.h>
#include "cm5_os/world/world_model.hpp"
#include "packet.hpp"
#include "stream.hpp"

namespace comm {

// The decision state a status packet reports: csbp's active ids.
struct Decision {
  uint8_t role, behaviour, motion;
};

struct Station {
  uint8_t own_id;
  uint8_t sequence;
  uint16_t period_ms;
  uint32_t last_sent_ms;
  bool sent_once;
  FieldLimits limits;
  StreamParser parser;
  uint16_t accepted;
  uint16_t rejected[static_cast<uint8_t>(Reject::kCount)];
  Reject last_reject;
};

void station_init(Station& station, uint8_t own_id, uint16_t period_ms, const FieldLimits& limits);

// One whole packet (a datagram, or a frame of the serial stream): checked,
// then applied. Returns why it was not applied, kNone if it was.
Reject station_apply(Station& station, world::WorldModel& world, const uint8_t* packet, uint8_t length, uint32_t now_ms);
// One byte from the bridge's serial line.
void station_receive(Station& station, world::WorldModel& world, uint8_t byte, uint32_t now_ms);

// The status packet when one is due (every period_ms, in every game phase:
// the server shows the robots before the start too); its length, or 0.
uint8_t station_status_due(Station& station, const world::WorldModel& world, const Decision& decision, uint32_t now_ms,
                           uint8_t* out);
// The status packet of this moment, due or not.
uint8_t station_status(Station& station, const world::WorldModel& world, const Decision& decision, uint32_t now_ms,
                       uint8_t* out);

}  // namespace comm

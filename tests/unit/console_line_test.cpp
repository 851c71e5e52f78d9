// The CM5's serial line split between the terminal and the team station
// (cm5_os/comm/console_line): lines, a bad or corrupt line, backspace, a
// packet switching to the stream decoder and back, silence ending it.
#include <gtest/gtest.h>

#include <string>

#include "cm5_os/comm/console_line.hpp"
#include "cm5_os/csbp/planner.hpp"

namespace {

struct Rig {
  comm::ConsoleLine console;
  comm::Station station;
  world::WorldModel world;
  Rig() {
    comm::console_line_init(console);
    comm::station_init(station, 1, 500, comm::FieldLimits{csbp::kRoleCount, csbp::kBehaviourCount, csbp::kMotionCount,
                                                          csbp::kStrategyCount});
    world::world_init(world, 1, world::Pose2{0, 0, 0});
  }
  // Feeds bytes at `now`; the events that were not kNone, as letters (L line, B bad, P packet).
  std::string feed(const std::string& bytes, uint32_t now = 0) {
    std::string events;
    for (char c : bytes) {
      comm::ConsoleEvent e = comm::console_line_feed(console, station, world, static_cast<uint8_t>(c), now);
      if (e == comm::ConsoleEvent::kLine) events += 'L';
      if (e == comm::ConsoleEvent::kBadLine) events += 'B';
      if (e == comm::ConsoleEvent::kPacket) events += 'P';
    }
    return events;
  }
};

std::string server_packet(comm::ServerCommand command, bool corrupt = false) {
  uint8_t out[comm::kMaxPacketBytes];
  uint8_t n = comm::encode_server(comm::Header{comm::PacketType::kServer, comm::kServerId, 7},
                                  comm::ServerPacket{command, comm::kBroadcastTarget, 0, 0, false}, out);
  if (corrupt) out[9] ^= 1;
  return std::string(reinterpret_cast<char*>(out), n);
}

TEST(ConsoleLine, LinesEndAtCrOrLfAndEmptyOnesAreSkipped) {
  Rig rig;
  EXPECT_EQ(rig.feed("status\r\n"), "L");
  EXPECT_STREQ(rig.console.line, "status");
  EXPECT_EQ(rig.feed("\r\n\n"), "");
  EXPECT_EQ(rig.feed("role attaxx\b\bcker\n"), "L");
  EXPECT_STREQ(rig.console.line, "role attacker");
}

TEST(ConsoleLine, ACorruptOrTooLongLineIsBadAsAWhole) {
  Rig rig;
  EXPECT_EQ(rig.feed("role \xff" "defender\r"), "B");
  EXPECT_EQ(rig.feed("\x01start\r"), "B");
  EXPECT_EQ(rig.feed(std::string(comm::kConsoleLineBytes, 'a') + "\r"), "B");
  EXPECT_EQ(rig.console.bad_lines, 3);
  EXPECT_EQ(rig.feed(std::string(comm::kConsoleLineBytes - 1, 'a') + "\r"), "L") << "the longest line that fits";
  EXPECT_EQ(rig.feed("stop\r"), "L") << "the next line is good again";
}

TEST(ConsoleLine, APacketGoesToTheStationAndTheLineComesBack) {
  Rig rig;
  rig.world.game.phase = world::GamePhase::kPlaying;
  EXPECT_EQ(rig.feed(server_packet(comm::ServerCommand::kGameStop, true), 10), "");
  EXPECT_EQ(rig.world.game.phase, world::GamePhase::kPlaying) << "a corrupt packet changes nothing";
  comm::console_line_idle(rig.console, rig.station, 40);  // 30 ms of silence: back to lines
  EXPECT_FALSE(rig.console.in_stream);
  EXPECT_EQ(rig.feed(server_packet(comm::ServerCommand::kGameStop), 50), "P");
  EXPECT_EQ(rig.console.last_reject, comm::Reject::kNone);
  EXPECT_EQ(rig.world.game.phase, world::GamePhase::kStopped);
  EXPECT_EQ(rig.feed("status\r", 51), "L") << "a line right after a packet";
  // 'F' inside a line is text, not a packet.
  EXPECT_EQ(rig.feed("role F\r", 52), "L");
  EXPECT_STREQ(rig.console.line, "role F");
}

}  // namespace

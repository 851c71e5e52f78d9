// The team messages of a match (robot_sim --match 2v2; thesis 4.2.2): each
// robot's cm5_os/comm Station behind its own serial-to-WLAN converter
// (host/comm/wlan_bridge: a real UDP socket on loopback), its status going
// to its team mate and the game server every kStatusPeriodMs; the game
// server (host/comm/game_server) sending the game's start and stop, which
// each robot's station puts into its world model (the Strategy layer plays
// kRoleNone, the robot stands, until the start and after the stop).
//
// Each robot's period() runs on its master's turn (turns.hpp), the server's
// on robot 0's; loopback delivers a datagram before sendto returns, so a
// robot reads its mates' status in its next period.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>
#include "cm5_os/comm/station.hpp"
#include "host/comm/game_server.hpp"
#include "host/comm/wlan_bridge.hpp"

namespace host {

class MatchRadio {
 public:
  static constexpr uint16_t kStatusPeriodMs = 500;

  // Robot k of team teams[k], its station's id ids[k] (its player number).
  MatchRadio(const std::vector<uint8_t>& teams, const std::vector<uint8_t>& ids);

  // Robot k's period: what its bridge received into its station (and so
  // its world model), then its status when one is due.
  void robot_period(std::size_t k, ::world::WorldModel& world, const ::comm::Decision& decision, uint32_t now_ms);
  // The server: `command` to every robot; the statuses that came in.
  void server_send(::comm::ServerCommand command);
  void server_poll();

  struct Figures {
    int datagrams_sent = 0, datagrams_received = 0;  // the robot's bridge
    uint16_t accepted = 0, rejected = 0;             // its station's packets
  };
  Figures figures(std::size_t k) const;
  int server_sent() const { return server_sent_; }
  int server_received() const { return server_received_; }
  const ::comm::FieldLimits& limits() const { return limits_; }

 private:
  struct Robot {
    ::comm::Station station;
    std::unique_ptr<comm::WlanBridge> bridge;
    int received = 0;
  };
  ::comm::FieldLimits limits_;
  std::vector<Robot> robots_;
  std::unique_ptr<comm::GameServer> server_;
  int server_sent_ = 0, server_received_ = 0;
  std::vector<uint8_t> serial_;
};

}  // namespace host

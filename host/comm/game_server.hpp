// The game server of thesis 4.2.2: an external computer that sends the
// game start and stop signals and the configuration as server packets, and
// gathers the robots' status packets to show them ("on the server side,
// the same was done but the information was just visualized for
// debugging"). Bad packets are counted by reason, never kept.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <vector>
#include "cm5_os/comm/packet.hpp"
#include "host/comm/udp_socket.hpp"

namespace host {
namespace comm {

class GameServer {
 public:
  GameServer(const ::comm::FieldLimits& limits, uint16_t port = 0);
  uint16_t port() const { return socket_.port(); }
  void set_robots(const std::vector<uint16_t>& ports) { robots_ = ports; }

  void send(const ::comm::ServerPacket& packet);
  // Status packets received within timeout_ms; returns how many were kept.
  int poll(int timeout_ms);

  // The latest status of each robot, keyed by robot_key(team, id): both
  // teams number their players from 1.
  static uint16_t robot_key(uint8_t team, uint8_t id) { return static_cast<uint16_t>(team << 8 | id); }
  const std::map<uint16_t, ::comm::StatusPacket>& robots() const { return latest_; }
  int rejected(::comm::Reject reason) const { return rejected_[static_cast<size_t>(reason)]; }

 private:
  ::comm::FieldLimits limits_;
  UdpSocket socket_;
  std::vector<uint16_t> robots_;
  uint8_t sequence_ = 0;
  std::map<uint16_t, ::comm::StatusPacket> latest_;
  std::array<int, static_cast<size_t>(::comm::Reject::kCount)> rejected_{};
};

}  // namespace comm
}  // namespace host

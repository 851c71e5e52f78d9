#include "match_radio.hpp"

#include "cm5_os/csbp/ids.hpp"

namespace host {

MatchRadio::MatchRadio(const std::vector<uint8_t>& teams, const std::vector<uint8_t>& ids)
    : limits_{csbp::kRoleCount, csbp::kBehaviourCount, csbp::kMotionCount, csbp::kStrategyCount},
      robots_(teams.size()) {
  server_ = std::make_unique<comm::GameServer>(limits_);
  std::vector<uint16_t> ports;
  for (std::size_t k = 0; k < robots_.size(); ++k) {
    ::comm::station_init(robots_[k].station, ids[k], kStatusPeriodMs, limits_);
    robots_[k].bridge = std::make_unique<comm::WlanBridge>();
    ports.push_back(robots_[k].bridge->port());
  }
  // Loopback has no broadcast: each bridge sends to its mates and the server.
  for (std::size_t k = 0; k < robots_.size(); ++k) {
    std::vector<uint16_t> peers;
    for (std::size_t j = 0; j < robots_.size(); ++j)
      if (j != k && teams[j] == teams[k]) peers.push_back(ports[j]);
    peers.push_back(server_->port());
    robots_[k].bridge->set_peers(peers);
  }
  server_->set_robots(ports);
}

void MatchRadio::robot_period(std::size_t k, ::world::WorldModel& world, const ::comm::Decision& decision,
                              uint32_t now_ms) {
  Robot& r = robots_[k];
  serial_.clear();
  r.received += r.bridge->to_robot(serial_, 0);
  for (uint8_t byte : serial_) ::comm::station_receive(r.station, world, byte, now_ms);
  uint8_t packet[::comm::kMaxPacketBytes];
  const uint8_t n = ::comm::station_status_due(r.station, world, decision, now_ms, packet);
  if (n > 0) r.bridge->from_robot(packet, n);  // the USART's bytes
}

void MatchRadio::server_send(::comm::ServerCommand command) {
  server_->send({command, ::comm::kBroadcastTarget, 0, 0, false});
  server_sent_ += static_cast<int>(robots_.size());
}

void MatchRadio::server_poll() { server_received_ += server_->poll(0); }

MatchRadio::Figures MatchRadio::figures(std::size_t k) const {
  const Robot& r = robots_[k];
  Figures f;
  f.datagrams_sent = r.bridge->datagrams_sent();
  f.datagrams_received = r.received;
  f.accepted = r.station.accepted;
  for (uint16_t n : r.station.rejected) f.rejected = static_cast<uint16_t>(f.rejected + n);
  return f;
}

}  // namespace host

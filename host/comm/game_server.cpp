#include "game_server.hpp"

namespace host {
namespace comm {

GameServer::GameServer(const ::comm::FieldLimits& limits, uint16_t port) : limits_(limits), socket_(port) {}

void GameServer::send(const ::comm::ServerPacket& packet) {
  uint8_t bytes[::comm::kMaxPacketBytes];
  const uint8_t length = ::comm::encode_server({::comm::PacketType::kServer, ::comm::kServerId, sequence_++}, packet, bytes);
  for (uint16_t robot : robots_) socket_.send_to(robot, bytes, length);
}

int GameServer::poll(int timeout_ms) {
  int kept = 0, received = 0;
  std::vector<uint8_t> datagram;
  while (socket_.receive(datagram, received++ == 0 ? timeout_ms : 0)) {
    ::comm::Decoded decoded;
    ::comm::Reject reason = datagram.size() > ::comm::kMaxPacketBytes
                                ? ::comm::Reject::kBadLength
                                : ::comm::decode(datagram.data(), uint8_t(datagram.size()), limits_, decoded);
    if (reason == ::comm::Reject::kNone && decoded.header.type != ::comm::PacketType::kStatus)
      reason = ::comm::Reject::kBadSender;  // another server on the channel
    if (reason != ::comm::Reject::kNone) {
      ++rejected_[static_cast<size_t>(reason)];
      continue;
    }
    latest_[robot_key(decoded.status.team, decoded.header.sender)] = decoded.status;
    ++kept;
  }
  return kept;
}

}  // namespace comm
}  // namespace host

// The serial-to-WLAN converter of the 2008 robots (thesis 4.2.2) on the
// host: its serial side is the CM5's second USART (bytes both ways), its
// network side a real UDP socket on loopback. Each packet the robot writes
// (framed as the converter's packing does, here by cm5_os/comm's stream
// parser) goes out as one datagram to every port of the team list; every
// datagram received is written down the line as it came, junk included:
// the robot's own parser judges it.
#pragma once
#include <cstdint>
#include <vector>
#include "cm5_os/comm/stream.hpp"
#include "host/comm/udp_socket.hpp"

namespace host {
namespace comm {

class WlanBridge {
 public:
  explicit WlanBridge(uint16_t port = 0);
  uint16_t port() const { return socket_.port(); }
  // Where the robot's packets go (team mates and the server).
  void set_peers(const std::vector<uint16_t>& ports) { peers_ = ports; }

  // A byte the robot sent on its serial line.
  void from_robot(uint8_t byte);
  void from_robot(const uint8_t* data, size_t length);
  // Datagrams received within timeout_ms, appended as bytes for the robot.
  // Returns how many datagrams came.
  int to_robot(std::vector<uint8_t>& serial, int timeout_ms);
  int datagrams_sent() const { return sent_; }

 private:
  UdpSocket socket_;
  std::vector<uint16_t> peers_;
  ::comm::StreamParser framer_{};
  int sent_ = 0;
};

}  // namespace comm
}  // namespace host

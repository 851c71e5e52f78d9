#include "wlan_bridge.hpp"

namespace host {
namespace comm {

WlanBridge::WlanBridge(uint16_t port) : socket_(port) { ::comm::stream_reset(framer_); }

void WlanBridge::from_robot(uint8_t byte) {
  const uint8_t length = ::comm::stream_feed(framer_, byte);
  if (!length) return;
  for (uint16_t peer : peers_) socket_.send_to(peer, framer_.buffer, length);
  ++sent_;
}

void WlanBridge::from_robot(const uint8_t* data, size_t length) {
  for (size_t i = 0; i < length; ++i) from_robot(data[i]);
}

int WlanBridge::to_robot(std::vector<uint8_t>& serial, int timeout_ms) {
  int count = 0;
  std::vector<uint8_t> datagram;
  while (socket_.receive(datagram, count == 0 ? timeout_ms : 0)) {
    serial.insert(serial.end(), datagram.begin(), datagram.end());
    ++count;
  }
  return count;
}

}  // namespace comm
}  // namespace host

// A UDP socket on the loopback interface: the network side of the
// serial-to-WLAN bridge and the game server (thesis 4.2.2). Loopback has no
// broadcast, so a "broadcast" is a datagram to each port of the team's
// list. Errors of the system calls throw std::runtime_error naming the call.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace host {
namespace comm {

class UdpSocket {
 public:
  explicit UdpSocket(uint16_t port = 0);  // 0: a free port
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  uint16_t port() const { return port_; }
  void send_to(uint16_t port, const uint8_t* data, size_t length);
  // The next datagram, waiting up to timeout_ms (0: only what is there);
  // false if none came.
  bool receive(std::vector<uint8_t>& datagram, int timeout_ms);

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

}  // namespace comm
}  // namespace host

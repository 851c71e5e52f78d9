#include "udp_socket.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace host {
namespace comm {

namespace {

[[noreturn]] void fail(const char* call) { throw std::runtime_error(std::string("udp: ") + call + ": " + std::strerror(errno)); }

sockaddr_in loopback(uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

UdpSocket::UdpSocket(uint16_t port) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) fail("socket");
  sockaddr_in a = loopback(port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd_);
    fail("bind");
  }
  socklen_t size = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &size) != 0) {
    ::close(fd_);
    fail("getsockname");
  }
  port_ = ntohs(a.sin_port);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSocket::send_to(uint16_t port, const uint8_t* data, size_t length) {
  sockaddr_in a = loopback(port);
  if (::sendto(fd_, data, length, 0, reinterpret_cast<sockaddr*>(&a), sizeof a) != static_cast<ssize_t>(length))
    fail("sendto");
}

bool UdpSocket::receive(std::vector<uint8_t>& datagram, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready < 0) fail("poll");
  if (ready == 0) return false;
  datagram.resize(2048);
  const ssize_t n = ::recv(fd_, datagram.data(), datagram.size(), 0);
  if (n < 0) fail("recv");
  datagram.resize(static_cast<size_t>(n));
  return true;
}

}  // namespace comm
}  // namespace host

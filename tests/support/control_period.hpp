// One control period's packets on the attacker's bus, as the master sends
// them and the others answer (none to the vision module, id 200), and a
// sender for it: the traffic of the vision images' receive-path tests
// (tests/simavr/vision_fw_rx_simavr_test.cpp, vision_fw_edges_simavr_test.cpp).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "host/bus/bus_master.hpp"
#include "mcu/dxl/protocol.hpp"
#include "support/packets.hpp"

namespace test {

// The SYNC_WRITE of 22 goals (broadcast), then the IMU's and both feet's
// reads and the 16 position reads, each with its status packet.
inline Bytes control_period_traffic() {
  Bytes out;
  auto add = [&out](const Bytes& b) { out.insert(out.end(), b.begin(), b.end()); };
  std::vector<Bytes> blocks;
  for (uint8_t id = 1; id <= 22; ++id) blocks.push_back({id, static_cast<uint8_t>(0x00 + id), 0x02});
  add(sync_write(30, 2, blocks));
  add(instruction(110, dxl::kRead, {24, 12}));
  add(status(110, 0, Bytes(12, 0x11)));
  for (uint8_t foot : {111, 112}) {
    add(instruction(foot, dxl::kRead, {24, 8}));
    add(status(foot, 0, Bytes(8, 0x22)));
  }
  for (uint8_t id = 1; id <= 16; ++id) {
    add(instruction(id, dxl::kRead, {36, 2}));
    add(status(id, 0, {0x00, 0x02}));
  }
  return out;
}

// In chunks of at most 255 bytes (BusMaster::send's length), back to back.
inline void send_all(host::BusMaster& port, const Bytes& bytes) {
  for (std::size_t i = 0; i < bytes.size(); i += 255)
    port.send(bytes.data() + i, static_cast<uint8_t>(std::min<std::size_t>(255, bytes.size() - i)));
}

}  // namespace test

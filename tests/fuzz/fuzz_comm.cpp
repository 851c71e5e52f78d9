// libFuzzer target: the team messages (cm5_os/comm). The input is the
// serial line from the WLAN bridge; every packet the stream parser hands on
// must be a whole packet with a good CRC, made of consecutive bytes among
// the last kMaxPacketBytes fed (the tail, or found inside a bad frame); every packet the station applies must decode, and re-encode to the
// very same bytes; a rejected packet must leave the team mates and the game
// state as they were. The sources are compiled in here (the fuzz build links
// only the protocol core, mk/fuzz.mk).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "cm5_os/comm/packet.cpp"
#include "cm5_os/comm/station.cpp"
#include "cm5_os/comm/stream.cpp"
#include "cm5_os/world/field_map.cpp"
#include "cm5_os/world/percept.cpp"
#include "cm5_os/world/pose_ekf.cpp"
#include "cm5_os/world/world_model.cpp"

namespace {
[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_comm invariant broken: %s\n", what);
  std::abort();
}
const comm::FieldLimits kLimits{4, 8, 8, 3};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  world::WorldModel w;
  world::world_init(w, 2, world::Pose2{0, 0, 0});
  comm::Station station;
  comm::station_init(station, 2, 500, kLimits);
  std::vector<uint8_t> fed;
  for (size_t i = 0; i < size; ++i) {
    fed.push_back(data[i]);
    const world::WorldModel before = w;
    const uint8_t n = comm::stream_feed(station.parser, data[i]);
    if (!n) continue;
    const uint8_t* p = station.parser.buffer;
    if (n > comm::kMaxPacketBytes || n > fed.size()) fail("a frame longer than the bytes fed");
    bool found = false;
    for (size_t end = fed.size(); end >= n && end + comm::kMaxPacketBytes >= fed.size() && !found; --end)
      found = std::memcmp(p, fed.data() + end - n, n) == 0;
    if (!found) fail("a frame that is not among the last bytes fed");
    const uint16_t crc = static_cast<uint16_t>(p[n - 2] | p[n - 1] << 8);
    if (crc != comm::crc16(p + 2, static_cast<uint8_t>(n - 4))) fail("a frame with a bad CRC handed on");
    const comm::Reject r = comm::station_apply(station, w, p, n, static_cast<uint32_t>(i));
    comm::Decoded d;
    const comm::Reject again = comm::decode(p, n, kLimits, d);
    if (r == comm::Reject::kNone) {
      if (again != comm::Reject::kNone) fail("applied but does not decode");
      uint8_t re[comm::kMaxPacketBytes];
      const uint8_t m = d.header.type == comm::PacketType::kStatus ? comm::encode_status(d.header, d.status, re)
                                                                   : comm::encode_server(d.header, d.server, re);
      if (m != n || std::memcmp(re, p, n) != 0) fail("an applied packet does not re-encode to its bytes");
    } else if (std::memcmp(&before.mates, &w.mates, sizeof w.mates) != 0 ||
               std::memcmp(&before.game, &w.game, sizeof w.game) != 0) {
      fail("a rejected packet changed the world model");
    }
  }
  return 0;
}

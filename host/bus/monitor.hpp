// The bus monitor: decodes every frame on the virtual bus into one line per
// packet, like a logic analyser with a Dynamixel decoder.
//
// Frames from a master endpoint are instructions, frames from any other
// endpoint are status packets. Masters are named with add_master(); when
// none is, the first endpoint that talks is taken as the master (on a
// Dynamixel bus the master always speaks first). Each talker has its own
// reassembly, so a status that collides with an instruction is reported as
// a collision, not as a mixed-up packet.
//
// One line per event (docs/bus.md has the full format):
//
//   <start of first byte, us> <dir> <text>
//        102.000 -> id=1 READ addr=36 len=2
//        190.500 <- status id=1 err=0 [00 02]
//        400.000 <- status id=1 err=0x08 RANGE
//        500.000 -> id=1 PING BAD_CHECKSUM chk=0x00 want=0xFB
//        600.000 !! collision: 3 garbled frames
//        700.000 !! timeout: 1500.000 us after 3 bytes [FF FF 01], dropped
//        800.000 ?? noise [12 34]
//
// `->` master to devices, `<-` device to master, `!!` a fault on the
// wire, `??` bytes that are not part of a packet.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>
#include "bus.hpp"

namespace host {

// "PING", "READ", ... "SYNC_WRITE"; "INSTR_0x42" for unknown codes.
std::string instruction_name(uint8_t instruction);
// "0" for no error; else the hex value and the bits by name, e.g.
// "0x18 RANGE|CHECKSUM".
std::string error_text(uint8_t error);
// The bits in words for people (the dxl tool): "range error, checksum
// error"; "" for 0.
std::string error_names_long(uint8_t error);
// One whole packet (FF FF ID LEN ... CHK, `size` = LEN + 4) as the monitor
// prints it, an instruction or a status; a wrong checksum is named.
std::string packet_text(const uint8_t* packet, std::size_t size, bool instruction);

class Monitor {
 public:
  struct Counters {
    uint64_t instructions = 0;
    uint64_t statuses = 0;
    uint64_t checksum_errors = 0;
    uint64_t collisions = 0;       // runs of garbled frames
    uint64_t garbled_frames = 0;
    uint64_t timeouts = 0;         // partial packets dropped for a gap between bytes
    uint64_t noise_bytes = 0;
  };

  // Lines go to `out`, which must outlive the monitor.
  explicit Monitor(std::ostream& out);
  ~Monitor();
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  // Subscribes to the bus. The bus may outlive the monitor: the
  // subscription goes quiet when the monitor is destroyed.
  void listen_to(Bus& bus);
  void add_master(const SerialEndpoint& endpoint);

  // A gap longer than this between two bytes of a packet drops the packet
  // (the slave parser's rule, 100 ms, by default).
  void set_inter_byte_timeout(Time timeout);

  // Feeds one frame (the bus listener calls this; tests may too).
  void on_frame(const Bus::Frame& frame);
  // Reports what is still pending at `now`: partial packets as timeouts
  // when their gap has passed, a run of garbled frames. Call at the end of a
  // run.
  void flush(Time now);

  const Counters& counters() const { return counters_; }

 private:
  struct Assembly {
    std::vector<uint8_t> bytes;  // of the packet in progress, from its first FF
    std::vector<uint8_t> noise;  // bytes before a header
    Time start = 0;              // of the packet's first byte
    Time second_start = 0;       // of its second header byte (FF FF FF: the header moves on)
    Time noise_start = 0;
    Time last_end = 0;           // end of the last byte
    bool instruction = false;
  };
  struct Sink;
  void feed(Assembly& a, const Bus::Frame& frame);
  void packet_done(Assembly& a);
  void report_noise(Assembly& a);
  void report_garbled();
  void line(Time at, const char* direction, const std::string& text);

  std::ostream& out_;
  std::shared_ptr<Sink> sink_;  // what a bus listener reaches, cleared on destruction
  std::vector<const SerialEndpoint*> masters_;
  std::map<const SerialEndpoint*, Assembly> assemblies_;
  Time inter_byte_timeout_;
  uint64_t garbled_run_ = 0;
  Time garbled_start_ = 0;
  Counters counters_;
};

}  // namespace host

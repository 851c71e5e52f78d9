// The real vision_fw image (build/avr/vision_fw.elf) in simavr under other
// devices' traffic (docs/vision_fw.md, "On the robot's bus"): the receive
// interrupt's cycles a byte, for packets to other IDs and to the module;
// the headers and a SYNC_WRITE's blocks the top half follows, as the parser
// would; every camera line of every frame read while a robot's control
// period floods the bus; a foreign packet whose length byte is corrupt
// costs the module's next packet no more than the stated bound.
#include <gtest/gtest.h>
#include <simavr/sim_avr.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/simavr/pin_meter.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"
#include "support/control_period.hpp"
#include "support/packets.hpp"
#include "support/region_keys.hpp"
#include "support/simavr_vision_on_bus.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"

namespace {

using mcu::host::kMs;
using mcu::host::kUs;
namespace reg = vision_fw::reg;
// The busy view's frames under the control period's traffic, in camera
// lines, measured: UnderARobotsControlPeriodsTraffic... (docs/vision_fw.md):
// 140.0, the camera's frame (every frame, every line), since the top half
// follows the headers and a SYNC_WRITE's blocks; 280 (2 frames a second)
// with the skip alone, 1 frame a second before it.
constexpr double kFrameLinesBound = 145.0;
// Receive-interrupt cycles a byte (ReceiveInterruptCycles...), measured
// 45.6, 38.0, 71.8, 50.9 and 170.3 (before the top half's headers: 117.9,
// 38.1, 167.4, 111.1, 171.2).
constexpr double kForeignShortBound = 55.0;
constexpr double kForeignLongBound = 45.0;
constexpr double kSyncWriteBound = 85.0;
constexpr double kPeriodBound = 60.0;
constexpr double kOwnWriteBound = 190.0;

// Cycles the AVR spends in the USART receive interrupt: from the cycle its
// vector (ATmega8: word 11) is taken to the reti that brings the stack
// pointer back above where it was, the bottom half it jumps into and any
// interrupt nested in it included. simavr's core steps one instruction a
// run() call; the meter wraps it.
class RxMeter {
 public:
  explicit RxMeter(avr_t* avr) : avr_(avr), run_(avr->run) {
    active_ = this;
    avr_->run = &RxMeter::run;
  }
  ~RxMeter() {
    avr_->run = run_;
    active_ = nullptr;
  }
  uint64_t cycles() const { return cycles_; }
  uint64_t entries() const { return entries_; }
  void clear() { cycles_ = entries_ = 0; }

 private:
  static constexpr uint32_t kRxVector = 11 * 2;  // byte address
  static void run(avr_t* avr) {
    active_->run_(avr);
    active_->step();
  }
  void step() {
    uint16_t sp = static_cast<uint16_t>(avr_->data[0x5D] | avr_->data[0x5E] << 8);
    if (!in_) {
      if (avr_->pc == kRxVector) {
        in_ = true;
        sp0_ = sp;
        start_ = avr_->cycle;
        ++entries_;
      }
    } else if (sp > sp0_) {
      in_ = false;
      cycles_ += avr_->cycle - start_;
    }
  }
  static RxMeter* active_;
  avr_t* avr_;
  void (*run_)(avr_t*);
  bool in_ = false;
  uint16_t sp0_ = 0;
  uint64_t start_ = 0;
  uint64_t cycles_ = 0;
  uint64_t entries_ = 0;
};
RxMeter* RxMeter::active_ = nullptr;

using test::control_period_traffic;
using test::send_all;

// A module with no camera on its pins waits for VSYNC with interrupts on:
// every byte's interrupt runs at once, unshared with line reads. Both
// images of the module (vision_fw, vision_fw_edges: the same receive path,
// mk/avr.mk's VISION_INC), the parameter the image.
enum class VisionImage { kGrid, kEdges };
class SimavrVisionRx : public ::testing::TestWithParam<VisionImage> {
 protected:
  static constexpr uint8_t kId = 200;
  SimavrVisionRx() : bus(scheduler), master_port(scheduler, bus), master(master_port) {
    const bool edges = GetParam() == VisionImage::kEdges;
    chip = std::make_unique<host::simavr::AvrChip>(
        scheduler, edges ? host::vision::vision_fw_edges_elf() : host::vision::vision_fw_elf(),
        edges ? "vision_edges" : "vision");
    chip->attach(bus);
    chip->power_on();
    master.timeout_us = 2000;
    master.retries = 3;
    run_for(5 * kMs);
  }
  void run_for(mcu::host::Time t) { scheduler.run_until(scheduler.now() + t); }
  // Receive-interrupt cycles a byte of `bytes`, sent `times` times with 1
  // ms between; back to back (1 Mbps: 160 cycles a byte), or with `gap`
  // between the bytes.
  double cycles_a_byte(const test::Bytes& bytes, int times, mcu::host::Time gap = 0) {
    RxMeter meter(chip->core());
    uint64_t received = chip->frames_received();
    for (int i = 0; i < times; ++i) {
      if (gap == 0) {
        send_all(master_port, bytes);
      } else {
        for (uint8_t b : bytes) {
          master_port.send(&b, 1);
          run_for(gap);
        }
      }
      run_for(1 * kMs);
    }
    master_port.discard_input();
    received = chip->frames_received() - received;
    EXPECT_EQ(received, bytes.size() * times);
    return static_cast<double>(meter.cycles()) / static_cast<double>(received);
  }

  mcu::host::Scheduler scheduler;
  host::Bus bus;
  host::BusMaster master_port;
  host::Master master;
  std::unique_ptr<host::simavr::AvrChip> chip;
};

TEST_P(SimavrVisionRx, ReceiveInterruptCyclesAForeignAndAnOwnByte) {
  // Foreign: reads of another id and their answers (8 bytes each).
  test::Bytes reads;
  for (uint8_t id = 1; id <= 16; ++id) {
    test::Bytes r = test::instruction(id, dxl::kRead, {36, 2});
    test::Bytes s = test::status(id, 0, {0x00, 0x02});
    reads.insert(reads.end(), r.begin(), r.end());
    reads.insert(reads.end(), s.begin(), s.end());
  }
  const double foreign_short = cycles_a_byte(reads, 4);
  // A long foreign packet: a WRITE of 61 parameters (67 bytes) to another id.
  const double foreign_long = cycles_a_byte(test::instruction(7, dxl::kWrite, test::Bytes(61, 0x30)), 8);
  // The SYNC_WRITE of 22 goals (broadcast: the module follows it for its block).
  std::vector<test::Bytes> blocks;
  for (uint8_t id = 1; id <= 22; ++id) blocks.push_back({id, 0x00, 0x02});
  const double sync = cycles_a_byte(test::sync_write(30, 2, blocks), 8);
  // A whole period of the attacker's traffic.
  const test::Bytes period = control_period_traffic();
  double whole;
  {
    RxMeter meter(chip->core());
    uint64_t received = chip->frames_received();
    for (int i = 0; i < 4; ++i) {
      send_all(master_port, period);
      run_for(2 * kMs);
    }
    received = chip->frames_received() - received;
    whole = static_cast<double>(meter.cycles()) / static_cast<double>(received);
  }
  // Own: unanswered WRITEs (status_return_level 1), 9 bytes each.
  ASSERT_EQ(master.write_byte(kId, reg::status_return_level, 1), dxl::Result::kOk);
  run_for(1 * kMs);
  test::Bytes own;
  for (int i = 0; i < 8; ++i) {
    test::Bytes w = test::instruction(kId, dxl::kWrite, {reg::min_pixels, static_cast<uint8_t>(4 + i)});
    own.insert(own.end(), w.begin(), w.end());
  }
  const double own_write = cycles_a_byte(own, 4);
  const double own_spaced = cycles_a_byte(own, 1, 100 * kUs);
  const double foreign_spaced = cycles_a_byte(reads, 1, 100 * kUs);
  uint8_t min_pixels = 0;
  ASSERT_EQ(master.read(kId, reg::min_pixels, 1, &min_pixels), dxl::Result::kOk);
  EXPECT_EQ(min_pixels, 11);
  EXPECT_LT(foreign_short, kForeignShortBound) << "others' READs and answers: their headers in the top half";
  EXPECT_LT(foreign_spaced, kForeignShortBound) << "the same 100 us apart";
  EXPECT_LT(foreign_long, kForeignLongBound);
  EXPECT_LT(sync, kSyncWriteBound) << "the SYNC_WRITE's blocks for others in the top half";
  EXPECT_LT(whole, kPeriodBound);
  EXPECT_LT(own_write, kOwnWriteBound);
  std::printf("%s receive interrupt, cycles a byte (bytes 160 cycles apart at 1 Mbps): foreign reads+answers %.1f, "
              "foreign 67-byte WRITE %.1f, SYNC_WRITE of 22 goals %.1f, a control period (%zu bytes) %.1f; own WRITEs %.1f; "
              "100 us apart: own %.1f, foreign reads+answers %.1f; %llu bytes overrun\n",
              GetParam() == VisionImage::kEdges ? "vision_fw_edges" : "vision_fw", foreign_short, foreign_long, sync,
              period.size(), whole, own_write, own_spaced, foreign_spaced,
              static_cast<unsigned long long>(chip->overruns()));
}

// The top half follows the headers (mcu::uart::hunt) as the parser would:
// a spare FF, noise, others' packets of LEN 0 and 1, a PING inside another
// device's WRITE (skipped whole), this device's packets whose data hold FF
// FF; and a SYNC_WRITE's blocks for others skipped in the top half
// (mcu::uart::skip_blocks) with the module's block taken wherever it lies,
// its data bytes equal to the module's ID taken as data, and a hit in a
// skipped block caught by the checksum.
TEST_P(SimavrVisionRx, TheTopHalfFollowsHeadersAndSyncWriteBlocksAsTheParserDoes) {
  master.retries = 0;
  auto answer = [&](const test::Bytes& before, const test::Bytes& packet) {
    test::Bytes bytes = before;
    bytes.insert(bytes.end(), packet.begin(), packet.end());
    master_port.discard_input();
    send_all(master_port, bytes);
    run_for(2 * kMs);
    test::Bytes got;
    uint8_t b;
    while (master_port.receive(b, 0)) got.push_back(b);
    return got;
  };
  const test::Bytes ping = test::instruction(kId, dxl::kPing);
  const test::Bytes pong = test::status(kId, 0);
  EXPECT_EQ(answer({0xFF}, ping), pong) << "FF FF FF: a spare FF";
  EXPECT_EQ(answer({0x00, 0x12, 0xFF, 0x34}, ping), pong) << "noise";
  EXPECT_EQ(answer({0xFF, 0xFF, 0x05, 0x00}, ping), pong) << "another's LEN 0";
  EXPECT_EQ(answer({0xFF, 0xFF, 0x05, 0x01}, ping), pong) << "another's LEN 1";
  test::Bytes inner = {reg::min_pixels};
  inner.insert(inner.end(), ping.begin(), ping.end());
  EXPECT_TRUE(answer(test::instruction(5, dxl::kWrite, inner), {}).empty()) << "a PING inside another's packet";
  EXPECT_EQ(answer(test::status(7, 0, {0xFF, 0xFF, kId}), ping), pong) << "FF FF and our ID in another's data";
  // This device's packets whose data hold FF FF: parsed whole.
  EXPECT_EQ(answer({}, test::instruction(kId, dxl::kWrite, {reg::min_pixels, 0xFF})), pong);
  EXPECT_EQ(answer({}, test::instruction(kId, dxl::kWrite, {reg::lut_data, 0xFF, 0xFF})), pong);
  EXPECT_EQ(answer({}, test::instruction(kId, dxl::kRead, {reg::min_pixels, 1})), test::status(kId, 0, {0xFF}));
  // SYNC_WRITEs of min_pixels and grid_threshold to 21 devices.
  auto sync = [&](int at, uint8_t value) {
    std::vector<test::Bytes> blocks;
    for (uint8_t id = 1; id <= 20; ++id) blocks.push_back({id, kId, kId});  // data equal to our ID
    blocks.insert(blocks.begin() + at, test::Bytes{kId, value, 3});
    return test::sync_write(reg::min_pixels, 2, blocks);
  };
  auto min_pixels = [&]() {
    uint8_t v = 0xEE;
    EXPECT_EQ(master.read(kId, reg::min_pixels, 1, &v), dxl::Result::kOk);
    return v;
  };
  for (int at : {0, 1, 10, 19, 20}) {
    const uint8_t value = static_cast<uint8_t>(10 + at);
    EXPECT_TRUE(answer(sync(at, value), {}).empty());
    EXPECT_EQ(min_pixels(), value) << "our block at " << at;
  }
  test::Bytes hit = sync(10, 77);
  hit[7 + 3 * 15 + 1] ^= 0x01;  // block 15's first data byte: skipped, in the checksum
  EXPECT_TRUE(answer(hit, {}).empty());
  EXPECT_EQ(min_pixels(), 30) << "a SYNC_WRITE with a bad checksum changes nothing";
  std::vector<test::Bytes> others;
  for (uint8_t id = 1; id <= 20; ++id) others.push_back({id, 40, 3});
  EXPECT_TRUE(answer(test::sync_write(reg::min_pixels, 2, others), {}).empty());
  EXPECT_EQ(min_pixels(), 30) << "without our block";
  EXPECT_EQ(answer(sync(10, 41), ping), pong) << "and the next packet's header after it";
  EXPECT_EQ(min_pixels(), 41);
}

TEST_P(SimavrVisionRx, ACorruptForeignLengthHidesTheNextOwnPacketAtMostTheSkipsLifetime) {
  // A READ for id 5 whose LEN was hit on the way (0x04 read as 0xF4): the
  // module skips 244 bytes that never come. The bus stays quiet; the skip
  // lapses within kSkipLifetimeTicks (2 ticks at 250 Hz: 4-8 ms), and a
  // PING 9 ms after it is answered on the first try.
  master.retries = 0;
  test::Bytes cut = test::instruction(5, dxl::kRead, {36, 2});
  cut[3] = 0xF4;
  master_port.send(cut.data(), static_cast<uint8_t>(cut.size()));
  run_for(1 * kMs);
  const bool hidden = master.ping(kId) != dxl::Result::kOk;  // 1..3 ms after: within the skip
  run_for(6 * kMs);
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk) << "9 ms after the corrupt length";
  // With traffic going on, the 244 bytes pass in 2.4 ms at 1 Mbps: a PING
  // after them is answered at once.
  master_port.send(cut.data(), static_cast<uint8_t>(cut.size()));
  test::Bytes filler;
  for (int i = 0; i < 30; ++i) {
    test::Bytes r = test::instruction(7, dxl::kRead, {36, 2});
    filler.insert(filler.end(), r.begin(), r.end());
  }
  send_all(master_port, filler);  // 240 bytes: 4 past the skip, then a packet's header on time
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk) << "after the skipped bytes";
  std::printf("a corrupt foreign length (244): a PING 1 ms after it %s; 9 ms after it answered\n",
              hidden ? "unanswered (skipped)" : "answered");
}

INSTANTIATE_TEST_SUITE_P(BothImages, SimavrVisionRx, ::testing::Values(VisionImage::kGrid, VisionImage::kEdges),
                         [](const ::testing::TestParamInfo<VisionImage>& info) {
                           return info.param == VisionImage::kEdges ? std::string("vision_fw_edges")
                                                                    : std::string("vision_fw");
                         });

// Under the control period's traffic, 4 ms of every 10 (the attacker's
// bus, docs/vision_fw.md "On the robot's bus"), at the busy field view:
// the frames' length in camera lines (PB1's fall to its rise), the lines
// the traffic costs, the module's own packets between the others'.
TEST_F(SimavrVisionOnBus, UnderARobotsControlPeriodsTrafficTheFramesLinesAreCounted) {
  host::simavr::PinMeter frame_done(*chip, 'B', 1);
  const test::Bytes period = control_period_traffic();
  master.retries = 0;
  int polls = 0, answered = 0;
  for (int p = 0; p < 100; ++p) {  // one second
    send_all(master_port, period);
    ++polls;
    uint8_t counter = 0;
    answered += master.read(kId, reg::frame_counter, 1, &counter) == dxl::Result::kOk;
    run_for(4 * kMs);
  }
  master_port.discard_input();
  // Frames begun and ended under the traffic: from PB1's fall to its rise.
  std::vector<double> lines;
  uint64_t start = 0;
  for (const host::simavr::PinEdge& e : frame_done.edges()) {
    if (!e.level) start = e.cycle;
    else if (start != 0) lines.push_back(static_cast<double>(e.cycle - start) / 16000.0);
  }
  ASSERT_GE(lines.size(), 2u);
  double sum = 0, worst = 0;
  for (double l : lines) sum += l, worst = std::max(worst, l);
  const double mean = sum / static_cast<double>(lines.size());
  // Frames back to back, every line read: from one frame's end (line 130 of
  // the camera's 140) to the next one's, 140 lines; a line lost makes the
  // frame end in the camera's next frame (280).
  master.retries = 80;
  uint8_t late = 0xEE;
  EXPECT_EQ(master.read(kId, reg::late_lines, 1, &late), dxl::Result::kOk);
  std::printf("under the control period's traffic (%zu bytes each 10 ms), the busy view: %zu frames in 1 s, "
              "%.1f camera lines each (worst %.1f; 140, the camera's frame, when every line is read), "
              "late_lines %d; %d of %d polls answered; %llu bytes lost to line reads; stack margin %d B\n",
              period.size(), lines.size(), mean, worst, late, answered, polls,
              static_cast<unsigned long long>(chip->overruns()), chip->stack_margin());
  EXPECT_GT(answered, 50) << "its own packets between the others' answered";
  EXPECT_LT(mean, kFrameLinesBound) << "the traffic's interrupts cost more lines than measured";
  EXPECT_LT(worst, kFrameLinesBound);
  EXPECT_GE(lines.size(), 4u) << "every camera frame a frame";
  EXPECT_EQ(late, 0);
  EXPECT_GE(chip->stack_margin(), 8);
}

}  // namespace

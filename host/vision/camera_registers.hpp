// The vision module's camera's register file as a TWI (SCCB) device: an
// OmniVision OV6620 at SCCB address 0xC0/0xC1 (docs/vision_fw.md, "Camera
// registers"; thesis 10.1: "Camera chip has an internal register table
// ... accessible through an I2C port"). One model for both simulations:
// the host build's TWI (mcu::host::Mcu::attach_twi) and the real image's
// in simavr (host/simavr/twi_part.hpp).
//
// SCCB as the OV chips take it: a write transfer's first byte is the
// sub-address, the bytes after it go to that register and the ones after
// it (the sub-address counts up); a read transfer returns the register at
// the last sub-address written, counting up. Registers past 0x4F do not
// exist (written: ignored; read: 0). MIDH and MIDL (0x1C, 0x1D: 0x7F,
// 0xA2, OmniVision's) are read-only. COMA's bit 7 (SRST) puts every
// register back to its reset value.
//
// One register acts on the stream, so a write over the bus can be seen
// in the frames: brightness (0x06, BRT) adds (BRT >> 4) - 8 to each Y
// nibble, clamped to 0..15 (reset 0x80: none). The rule is ours; the
// chip's brightness is an offset on Y too.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mcu/host/twi_slave.hpp"

namespace host {
namespace vision {

class CameraRegisters final : public mcu::host::TwiSlave {
 public:
  static constexpr uint8_t kAddress = 0x60;  // 7-bit: 0xC0 writes, 0xC1 reads
  static constexpr int kRegisterCount = 0x50;
  enum Register : uint8_t {
    kGain = 0x00, kSaturation = 0x03, kBrightness = 0x06, kExposure = 0x10, kClock = 0x11,
    kComA = 0x12, kComB = 0x13, kComC = 0x14, kHrefStart = 0x17, kHrefEnd = 0x18,
    kVsyncStart = 0x19, kVsyncEnd = 0x1A, kManufacturerHigh = 0x1C, kManufacturerLow = 0x1D,
  };
  struct Write {
    uint8_t address, value;
    bool operator==(const Write& o) const { return address == o.address && value == o.value; }
  };

  CameraRegisters();
  // The reset value of a register (0 for one past the file).
  static uint8_t reset_value(uint8_t address);

  uint8_t reg(uint8_t address) const { return address < kRegisterCount ? regs_[address] : 0; }
  // As the camera's own controls change a register (auto exposure...).
  void set_reg(uint8_t address, uint8_t value) {
    if (address < kRegisterCount) regs_[address] = value;
  }
  // Every data byte written over the bus since the last clear, in order.
  const std::vector<Write>& writes() const { return writes_; }
  uint32_t reads() const { return reads_; }
  void clear_log() {
    writes_.clear();
    reads_ = 0;
  }
  // Off the bus: no address is acknowledged (a camera not fitted or not powered).
  void set_present(bool present) { present_ = present; }
  // The bus stuck: SCL held low, no transfer completes.
  void set_holds_clock_low(bool held) { held_ = held; }

  // brightness's effect on a 120 x 320 nibble stream (Cb Y Cr Y ...).
  void apply(std::vector<uint8_t>& stream) const;

  // TwiSlave
  bool start(uint8_t address_byte) override;
  bool write(uint8_t byte) override;
  uint8_t read(bool ack) override;
  void stop() override { phase_ = Phase::kIdle; }
  bool holds_clock_low() const override { return held_; }

 private:
  enum class Phase { kIdle, kSubAddress, kData, kReading };
  void store(uint8_t address, uint8_t value);
  std::array<uint8_t, kRegisterCount> regs_{};
  uint8_t sub_address_ = 0;
  Phase phase_ = Phase::kIdle;
  bool present_ = true;
  bool held_ = false;
  std::vector<Write> writes_;
  uint32_t reads_ = 0;
};

}  // namespace vision
}  // namespace host

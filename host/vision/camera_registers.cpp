#include "host/vision/camera_registers.hpp"

#include <algorithm>

namespace host {
namespace vision {

// Reset values: COMA 0x24 (AGC and AWB on, YCrCb), COMC 0x04 (CIF), CLKRC
// 0, the full window 0x38-0xEA x 0x05-0x96, COMB 0x01 (16-bit bus, auto
// exposure), YOFF 0x80 (the OV6620 datasheet 1.11's register table, the
// Linux ov519 driver's set-up of the OV6620, AVRcam's and CMUcam3's);
// gain, colour gains, saturation, brightness and exposure as 0x00/0x80
// are ours (docs/vision_fw.md lists the sources and what is assumed).
uint8_t CameraRegisters::reset_value(uint8_t address) {
  switch (address) {
    case 0x01: case 0x02: case kSaturation: case kBrightness: case kExposure: case 0x21: return 0x80;
    case kComA: return 0x24;
    case kComB: return 0x01;
    case kComC: return 0x04;
    case kHrefStart: return 0x38;
    case kHrefEnd: return 0xEA;
    case kVsyncStart: return 0x05;
    case kVsyncEnd: return 0x96;
    case kManufacturerHigh: return 0x7F;
    case kManufacturerLow: return 0xA2;
    default: return 0x00;
  }
}

CameraRegisters::CameraRegisters() {
  for (int a = 0; a < kRegisterCount; ++a) regs_[a] = reset_value(static_cast<uint8_t>(a));
}

bool CameraRegisters::start(uint8_t address_byte) {
  phase_ = Phase::kIdle;
  if (!present_ || (address_byte >> 1) != kAddress) return false;
  phase_ = (address_byte & 1) ? Phase::kReading : Phase::kSubAddress;
  return true;
}

bool CameraRegisters::write(uint8_t byte) {
  if (phase_ == Phase::kSubAddress) {
    sub_address_ = byte;
    phase_ = Phase::kData;
    return true;
  }
  if (phase_ != Phase::kData) return false;
  writes_.push_back({sub_address_, byte});
  store(sub_address_, byte);
  ++sub_address_;
  return true;
}

uint8_t CameraRegisters::read(bool) {
  if (phase_ != Phase::kReading) return 0xFF;  // nobody drives SDA: it reads high
  ++reads_;
  return reg(sub_address_++);
}

void CameraRegisters::store(uint8_t address, uint8_t value) {
  if (address >= kRegisterCount || address == kManufacturerHigh || address == kManufacturerLow) return;
  if (address == kComA && (value & 0x80)) {  // SRST: everything to its reset value
    for (int a = 0; a < kRegisterCount; ++a) regs_[a] = reset_value(static_cast<uint8_t>(a));
    return;
  }
  regs_[address] = value;
}

void CameraRegisters::apply(std::vector<uint8_t>& stream) const {
  int offset = (regs_[kBrightness] >> 4) - 8;
  if (offset == 0) return;
  for (size_t i = 1; i < stream.size(); i += 2)  // Cb Y Cr Y: the odd bytes are Y
    stream[i] = static_cast<uint8_t>(std::min(15, std::max(0, stream[i] + offset)));
}

}  // namespace vision
}  // namespace host

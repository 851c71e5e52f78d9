// An AVR on an ISP programmer, for tests that run avrdude for real: a
// pseudo-terminal that answers as an STK500 version 1 programmer (Atmel
// AVR061, the commands avrdude's stk500v1 programmer sends) with a chip
// behind it: its signature, fuses, lock byte and flash, programmed through
// the serial programming instructions of the ATmega8/ATmega128 datasheets
// ("Serial Programming Instruction Set"). Flash programming only clears
// bits, as on the chip: a write without a chip erase first shows.
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace isp {

struct Chip {
  uint8_t signature[3];
  std::size_t flash_bytes;
  uint8_t lfuse, hfuse, efuse, lock;  // as it comes from the factory
  uint8_t efuse_bits;                  // the extended fuse's bits that exist (the others read 1)
};
// Datasheet signatures and factory fuses (1 MHz internal RC).
constexpr Chip kAtmega8{{0x1E, 0x93, 0x07}, 8192, 0xE1, 0xD9, 0xFF, 0xFF, 0x00};
constexpr Chip kAtmega128{{0x1E, 0x97, 0x02}, 131072, 0xE1, 0x99, 0xFD, 0xFF, 0x03};  // M103C, WDTON

class Target {
 public:
  explicit Target(const Chip& chip, uint8_t old_flash = 0x5A) : chip_(chip), flash_(chip.flash_bytes, old_flash) {}
  ~Target() { stop(); }
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;

  // Opens the pty and starts answering; false with the reason.
  bool start(std::string& error) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
      error = "posix_openpt failed";
      return false;
    }
    port_ = ptsname(master_);
    // Held open so that the master never sees a hang-up between clients; raw
    // until avrdude sets its own modes.
    slave_ = ::open(port_.c_str(), O_RDWR | O_NOCTTY);
    termios t{};
    if (slave_ < 0 || tcgetattr(slave_, &t) != 0) {
      error = "cannot open " + port_;
      return false;
    }
    cfmakeraw(&t);
    tcsetattr(slave_, TCSANOW, &t);
    running_ = true;
    thread_ = std::thread([this] { loop(); });
    return true;
  }
  void stop() {
    if (running_.exchange(false)) thread_.join();
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
    slave_ = master_ = -1;
  }
  const std::string& port() const { return port_; }

  // The chip's state, after the client is done.
  std::vector<uint8_t> flash() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return flash_;
  }
  uint8_t lfuse() const { return fuses(0); }
  uint8_t hfuse() const { return fuses(1); }
  uint8_t efuse() const { return fuses(2); }
  uint8_t lock_bits() const { return fuses(3); }
  int chip_erases() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return erases_;
  }

 private:
  uint8_t fuses(int which) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return which == 0 ? chip_.lfuse : which == 1 ? chip_.hfuse : which == 2 ? chip_.efuse : chip_.lock;
  }

  void loop() {
    std::vector<uint8_t> in;
    while (running_) {
      pollfd p{master_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0 || !(p.revents & POLLIN)) continue;
      uint8_t buffer[512];
      const ssize_t n = ::read(master_, buffer, sizeof buffer);
      if (n <= 0) continue;
      in.insert(in.end(), buffer, buffer + n);
      for (;;) {
        const std::size_t length = command_length(in);
        if (length == 0 || in.size() < length) break;
        std::vector<uint8_t> command(in.begin(), in.begin() + static_cast<long>(length));
        in.erase(in.begin(), in.begin() + static_cast<long>(length));
        const std::vector<uint8_t> reply = answer(command);
        if (!reply.empty() && ::write(master_, reply.data(), reply.size()) < 0) return;
      }
    }
  }

  // AVR061's commands: the bytes up to and with the Sync_CRC_EOP (0x20); 0 = not yet known.
  static std::size_t command_length(const std::vector<uint8_t>& b) {
    if (b.empty()) return 0;
    switch (b[0]) {
      case 0x30: case 0x31: case 0x50: case 0x51: case 0x52: case 0x75: return 2;
      case 0x41: return 3;
      case 0x40: case 0x55: return 4;
      case 0x74: return 5;
      case 0x56: return 6;
      case 0x42: return 22;
      case 0x45: return b.size() < 2 ? 0 : b[1] + 2u;  // the count includes itself
      case 0x64: return b.size() < 3 ? 0 : 5u + (b[1] << 8 | b[2]);
      default: return 1;
    }
  }

  std::vector<uint8_t> answer(const std::vector<uint8_t>& c) {
    constexpr uint8_t kInSync = 0x14, kOk = 0x10, kNoSync = 0x15, kUnknown = 0x12;
    if (c.size() == 1 && c[0] != 0x20) return {kUnknown};
    if (c.back() != 0x20) return {kNoSync};
    std::lock_guard<std::mutex> lock(mutex_);
    switch (c[0]) {
      case 0x41: {  // GET_PARAMETER: firmware 2.10, no top card, 5.0 V
        const uint8_t p = c[1];
        const uint8_t v = p == 0x80 ? 2 : p == 0x81 ? 2 : p == 0x82 ? 10 : p == 0x98 ? 0xFF : p == 0x84 ? 50 : 0;
        return {kInSync, v, kOk};
      }
      case 0x31: return {kInSync, 'A', 'V', 'R', ' ', 'S', 'T', 'K', kOk};
      case 0x55: address_ = static_cast<uint32_t>(c[1] | c[2] << 8); return {kInSync, kOk};  // a word address
      case 0x75: return {kInSync, chip_.signature[0], chip_.signature[1], chip_.signature[2], kOk};
      case 0x56: return {kInSync, spi(c[1], c[2], c[3], c[4]), kOk};
      case 0x64: {  // PROG_PAGE
        const std::size_t size = static_cast<std::size_t>(c[1] << 8 | c[2]);
        if (c[3] == 'F')
          for (std::size_t i = 0; i < size; ++i) {
            const std::size_t at = address_ * 2u + i;
            if (at < flash_.size()) flash_[at] &= c[4 + i];  // programming clears bits only
          }
        return {kInSync, kOk};
      }
      case 0x74: {  // READ_PAGE
        const std::size_t size = static_cast<std::size_t>(c[1] << 8 | c[2]);
        std::vector<uint8_t> reply{kInSync};
        for (std::size_t i = 0; i < size; ++i) {
          const std::size_t at = address_ * 2u + i;
          reply.push_back(c[3] == 'F' && at < flash_.size() ? flash_[at] : 0xFF);
        }
        reply.push_back(kOk);
        return reply;
      }
      default: return {kInSync, kOk};  // GET_SYNC, SET_PARAMETER, SET_DEVICE(_EXT), ENTER/LEAVE_PROGMODE
    }
  }

  // One serial programming instruction; its fourth byte out.
  uint8_t spi(uint8_t a, uint8_t b, uint8_t c, uint8_t d) {
    if (a == 0xAC && b == 0x80) {  // chip erase: flash and lock bits
      std::fill(flash_.begin(), flash_.end(), 0xFF);
      chip_.lock = 0xFF;
      ++erases_;
      return 0;
    }
    if (a == 0xAC && b == 0xA0) chip_.lfuse = d;
    if (a == 0xAC && b == 0xA8) chip_.hfuse = d;
    if (a == 0xAC && b == 0xA4) chip_.efuse = static_cast<uint8_t>((d & chip_.efuse_bits) | ~chip_.efuse_bits);
    if (a == 0xAC && (b & 0xE0) == 0xE0) chip_.lock = static_cast<uint8_t>(d | 0xC0);
    if (a == 0xAC) return 0;
    if (a == 0x50 && b == 0x00) return chip_.lfuse;
    if (a == 0x58 && b == 0x08) return chip_.hfuse;
    if (a == 0x50 && b == 0x08) return chip_.efuse;
    if (a == 0x58 && b == 0x00) return chip_.lock;
    if (a == 0x30) return chip_.signature[c & 3];
    if (a == 0x38) return 0xA5;  // the RC oscillator's calibration byte
    if (a == 0x20 || a == 0x28) {  // flash, low or high byte of a word
      const std::size_t at = (static_cast<std::size_t>(b << 8 | c) * 2u) + (a == 0x28);
      return at < flash_.size() ? flash_[at] : 0xFF;
    }
    return 0xFF;  // EEPROM and the rest: erased
  }

  Chip chip_;
  std::vector<uint8_t> flash_;
  uint32_t address_ = 0;
  int erases_ = 0;
  mutable std::mutex mutex_;
  int master_ = -1, slave_ = -1;
  std::string port_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

// An Intel hex file's bytes from address 0 (0xFF where it has none); false when malformed.
inline bool read_intel_hex(const std::string& text, std::vector<uint8_t>& image) {
  image.clear();
  uint32_t base = 0;
  std::size_t at = 0;
  auto hex = [&](std::size_t i) { return static_cast<uint8_t>(std::stoul(text.substr(i, 2), nullptr, 16)); };
  while ((at = text.find(':', at)) != std::string::npos) {
    if (at + 11 > text.size()) return false;
    const uint8_t count = hex(at + 1);
    const uint32_t address = static_cast<uint32_t>(hex(at + 3) << 8 | hex(at + 5));
    const uint8_t type = hex(at + 7);
    if (at + 11 + 2u * count > text.size()) return false;
    uint8_t sum = static_cast<uint8_t>(count + (address >> 8) + address + type);
    std::vector<uint8_t> data;
    for (uint8_t i = 0; i < count; ++i) data.push_back(hex(at + 9 + 2u * i));
    for (uint8_t v : data) sum = static_cast<uint8_t>(sum + v);
    if (static_cast<uint8_t>(sum + hex(at + 9 + 2u * count)) != 0) return false;
    if (type == 0x00) {
      if (image.size() < base + address + count) image.resize(base + address + count, 0xFF);
      for (uint8_t i = 0; i < count; ++i) image[base + address + i] = data[i];
    } else if (type == 0x01) {
      return true;
    } else if (type == 0x02 && count == 2) {
      base = static_cast<uint32_t>((data[0] << 8 | data[1]) << 4);
    } else if (type == 0x04 && count == 2) {
      base = static_cast<uint32_t>((data[0] << 8 | data[1]) << 16);
    }
    at += 11 + 2u * count;
  }
  return false;  // no end record
}

}  // namespace isp

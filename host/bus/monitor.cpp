#include "monitor.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>

#include "mcu/dxl/protocol.hpp"

namespace host {

namespace {

std::string hex_bytes(const uint8_t* bytes, std::size_t count) {
  std::string s = "[";
  char b[4];
  for (std::size_t i = 0; i < count; ++i) {
    std::snprintf(b, sizeof b, i ? " %02X" : "%02X", bytes[i]);
    s += b;
  }
  return s + "]";
}

std::string hex_bytes(const std::vector<uint8_t>& bytes) { return hex_bytes(bytes.data(), bytes.size()); }

struct ErrorBit {
  uint8_t bit;
  const char* short_name;
  const char* long_name;
};
constexpr ErrorBit kErrorBits[] = {
    {dxl::kInputVoltageError, "VOLTAGE", "input voltage error"},
    {dxl::kAngleLimitError, "ANGLE_LIMIT", "angle limit error"},
    {dxl::kOverheatingError, "OVERHEATING", "overheating error"},
    {dxl::kRangeError, "RANGE", "range error"},
    {dxl::kChecksumError, "CHECKSUM", "checksum error"},
    {dxl::kOverloadError, "OVERLOAD", "overload error"},
    {dxl::kInstructionError, "INSTRUCTION", "instruction error"},
    {0x80, "BIT7", "undefined error bit 7"},
};

std::string join_bits(uint8_t error, bool long_names, const char* separator) {
  std::string s;
  for (const ErrorBit& e : kErrorBits) {
    if (!(error & e.bit)) continue;
    if (!s.empty()) s += separator;
    s += long_names ? e.long_name : e.short_name;
  }
  return s;
}

}  // namespace

std::string instruction_name(uint8_t instruction) {
  switch (instruction) {
    case dxl::kPing: return "PING";
    case dxl::kRead: return "READ";
    case dxl::kWrite: return "WRITE";
    case dxl::kRegWrite: return "REG_WRITE";
    case dxl::kAction: return "ACTION";
    case dxl::kReset: return "RESET";
    case dxl::kSyncWrite: return "SYNC_WRITE";
    case dxl::kBulkRead: return "BULK_READ";
    default: {
      char b[16];
      std::snprintf(b, sizeof b, "INSTR_0x%02X", instruction);
      return b;
    }
  }
}

std::string error_text(uint8_t error) {
  if (error == 0) return "0";
  char b[8];
  std::snprintf(b, sizeof b, "0x%02X ", error);
  return b + join_bits(error, false, "|");
}

std::string error_names_long(uint8_t error) { return join_bits(error, true, ", "); }

struct Monitor::Sink {
  Monitor* monitor;
};

Monitor::Monitor(std::ostream& out)
    : out_(out), sink_(std::make_shared<Sink>(Sink{this})), inter_byte_timeout_(100 * mcu::host::kMs) {}

Monitor::~Monitor() { sink_->monitor = nullptr; }

void Monitor::listen_to(Bus& bus) {
  std::shared_ptr<Sink> sink = sink_;
  bus.listen([sink](const Bus::Frame& frame) {
    if (sink->monitor) sink->monitor->on_frame(frame);
  });
}

void Monitor::add_master(const SerialEndpoint& endpoint) {
  if (std::find(masters_.begin(), masters_.end(), &endpoint) == masters_.end()) masters_.push_back(&endpoint);
}

void Monitor::set_inter_byte_timeout(Time timeout) { inter_byte_timeout_ = timeout; }

void Monitor::line(Time at, const char* direction, const std::string& text) {
  char stamp[40];
  std::snprintf(stamp, sizeof stamp, "%10" PRId64 ".%03" PRId64 " %s ", at / mcu::host::kUs,
                (at % mcu::host::kUs) / mcu::host::kNs, direction);
  out_ << stamp << text << '\n';
}

void Monitor::report_garbled() {
  if (garbled_run_ == 0) return;
  ++counters_.collisions;
  line(garbled_start_, "!!", "collision: " + std::to_string(garbled_run_) + " garbled frame" +
                                 (garbled_run_ == 1 ? "" : "s"));
  garbled_run_ = 0;
}

void Monitor::report_noise(Assembly& a) {
  if (a.noise.empty()) return;
  counters_.noise_bytes += a.noise.size();
  line(a.noise_start, "??", "noise " + hex_bytes(a.noise));
  a.noise.clear();
}

void Monitor::on_frame(const Bus::Frame& frame) {
  if (masters_.empty() && frame.from) masters_.push_back(frame.from);
  Assembly& a = assemblies_[frame.from];
  if (frame.garbled) {
    if (garbled_run_ == 0) garbled_start_ = frame.start;
    ++garbled_run_;
    ++counters_.garbled_frames;
    // A garbled byte breaks whatever packet it was part of.
    a.bytes.clear();
    a.last_end = frame.end;
    return;
  }
  report_garbled();
  a.instruction = std::find(masters_.begin(), masters_.end(), frame.from) != masters_.end();
  feed(a, frame);
}

void Monitor::flush(Time now) {
  report_garbled();
  for (auto& entry : assemblies_) {
    Assembly& a = entry.second;
    if (!a.bytes.empty() && now - a.last_end > inter_byte_timeout_) {
      ++counters_.timeouts;
      line(a.start, "!!", "timeout: incomplete " + std::string(a.instruction ? "instruction " : "status ") +
                              hex_bytes(a.bytes) + ", dropped");
      a.bytes.clear();
    }
    report_noise(a);
  }
}

void Monitor::feed(Assembly& a, const Bus::Frame& frame) {
  if (!a.bytes.empty() && frame.start - a.last_end > inter_byte_timeout_) {
    ++counters_.timeouts;
    char gap[48];
    Time g = frame.start - a.last_end;
    std::snprintf(gap, sizeof gap, "%" PRId64 ".%03" PRId64 " us", g / mcu::host::kUs,
                  (g % mcu::host::kUs) / mcu::host::kNs);
    line(a.start, "!!", std::string("timeout: ") + gap + " after " + std::to_string(a.bytes.size()) + " bytes " +
                            hex_bytes(a.bytes) + ", dropped");
    a.bytes.clear();
  }
  a.last_end = frame.end;
  uint8_t byte = frame.byte;
  std::size_t n = a.bytes.size();
  if (n < 2) {
    if (byte == dxl::kHeader) {
      if (n == 0) a.start = frame.start;
      a.second_start = frame.start;
      a.bytes.push_back(byte);
      if (a.bytes.size() == 2) report_noise(a);
      return;
    }
    // Not a header: everything so far is noise.
    if (a.noise.empty()) a.noise_start = n ? a.start : frame.start;
    a.noise.insert(a.noise.end(), a.bytes.begin(), a.bytes.end());
    a.noise.push_back(byte);
    a.bytes.clear();
    return;
  }
  if (n == 2 && byte == dxl::kHeader) {
    // FF FF FF: the first FF was a spare one.
    if (a.noise.empty()) a.noise_start = a.start;
    a.noise.push_back(dxl::kHeader);
    report_noise(a);
    a.start = a.second_start;
    a.second_start = frame.start;
    return;
  }
  a.bytes.push_back(byte);
  if (a.bytes.size() == 4 && byte < 2) {
    // A LEN below 2 cannot be a packet: the parser starts again.
    a.noise_start = a.start;
    a.noise.insert(a.noise.end(), a.bytes.begin(), a.bytes.end());
    a.bytes.clear();
    report_noise(a);
    return;
  }
  if (a.bytes.size() >= 4 && a.bytes.size() == 4u + a.bytes[3]) packet_done(a);
}

std::string packet_text(const uint8_t* p, std::size_t size, bool instruction) {
  uint8_t id = p[2];
  uint8_t code = p[4];
  const uint8_t* params = p + 5;
  std::size_t count = size - 6;
  std::string text;
  if (instruction) {
    text = "id=" + std::to_string(id) + " " + instruction_name(code);
    if (code == dxl::kRead && count == 2) {
      text += " addr=" + std::to_string(params[0]) + " len=" + std::to_string(params[1]);
    } else if ((code == dxl::kWrite || code == dxl::kRegWrite) && count >= 1) {
      text += " addr=" + std::to_string(params[0]) + " " + hex_bytes(params + 1, count - 1);
    } else if (code == dxl::kSyncWrite && count >= 2 && params[1] > 0 && (count - 2) % (params[1] + 1u) == 0) {
      std::size_t block = params[1] + 1u;
      text += " addr=" + std::to_string(params[0]) + " len=" + std::to_string(params[1]);
      for (std::size_t i = 2; i < count; i += block)
        text += " " + std::to_string(params[i]) + ":" + hex_bytes(params + i + 1, block - 1);
    } else if (code == dxl::kBulkRead && count >= 1 && (count - 1) % 3 == 0) {
      for (std::size_t i = 1; i < count; i += 3)
        text += " " + std::to_string(params[i + 1]) + ":" + std::to_string(params[i + 2]) + "/" +
                std::to_string(params[i]);
    } else if (count > 0) {
      text += " " + hex_bytes(params, count);
    }
  } else {
    text = "status id=" + std::to_string(id) + " err=" + error_text(code);
    if (count > 0) text += " " + hex_bytes(params, count);
  }
  uint8_t want = dxl::packet_checksum(p, static_cast<uint8_t>(size - 1));
  uint8_t got = p[size - 1];
  if (got != want) {
    char b[40];
    std::snprintf(b, sizeof b, " BAD_CHECKSUM chk=0x%02X want=0x%02X", got, want);
    text += b;
  }
  return text;
}

void Monitor::packet_done(Assembly& a) {
  const std::vector<uint8_t>& p = a.bytes;
  ++(a.instruction ? counters_.instructions : counters_.statuses);
  if (p.back() != dxl::packet_checksum(p.data(), static_cast<uint8_t>(p.size() - 1))) ++counters_.checksum_errors;
  line(a.start, a.instruction ? "->" : "<-", packet_text(p.data(), p.size(), a.instruction));
  a.bytes.clear();
}

}  // namespace host

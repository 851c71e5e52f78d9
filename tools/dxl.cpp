// dxl: talk Dynamixel Protocol 1.0 to a real bus (USB2Dynamixel) or to the
// simulator's pty, through the family's master core. Registers go by name
// from the device's own control table (tools/device_tables.hpp), picked by
// the model number the device reports.
//
//   dxl --port /dev/ttyUSB0 [--baud 1000000] [--timeout MS] scan [FIRST LAST]
//   dxl --port P ping ID | info ID | version ID | dump ID | reset ID
//   dxl --port P read ID ADDR LEN | read ID NAME
//   dxl --port P write ID ADDR BYTE... | write ID NAME VALUE
//   dxl --port P set-id ID NEW | set-baud ID BPS
//   dxl --port P monitor [SECONDS]
//
// Exit status: 0 done, 1 the device did not answer or answered an error,
// 2 bad arguments or the port would not open. docs/bus.md has the rest.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "host/bus/monitor.hpp"
#include "host/bus/serial_port.hpp"
#include "mcu/dxl/protocol.hpp"
#include "tools/bus_tool.hpp"
#include "tools/device_tables.hpp"

namespace {

using tool::kExitDevice;
using tool::kExitOk;
using tool::kExitUsage;
using tool::number;

// The addresses every device of the family (and every Dynamixel) shares.
constexpr uint8_t kModelAddress = 0, kVersionAddress = 2, kIdAddress = 3, kBaudAddress = 4, kDelayAddress = 5;

int usage(const char* why) {
  if (why) std::fprintf(stderr, "dxl: %s\n", why);
  std::fprintf(stderr,
               "usage: dxl --port DEVICE [--baud BPS] [--timeout MS] [--retries N] COMMAND\n"
               "  scan [FIRST LAST]      ping IDs FIRST..LAST (default 0 253), print model numbers\n"
               "  ping ID                ping one device\n"
               "  info ID                model, firmware version, baud rate, return delay\n"
               "  version ID             the firmware version alone\n"
               "  read ID ADDR LEN       read LEN bytes of the control table from ADDR\n"
               "  read ID NAME           read a register by name (e.g. present_position)\n"
               "  write ID ADDR BYTE...  write bytes to the control table from ADDR\n"
               "  write ID NAME VALUE    write a register by name, checked against its range\n"
               "  dump ID                every register of the device's table, by name\n"
               "  set-id ID NEW          change a device's ID (saved in its EEPROM)\n"
               "  set-baud ID BPS        change a device's baud rate (2000000 / (n + 1))\n"
               "  reset ID               factory reset (RESET instruction)\n"
               "  monitor [SECONDS]      print every packet heard on the port (until Ctrl-C)\n"
               "DEVICE is a USB2Dynamixel (/dev/ttyUSB0) or robot_sim --pty's /dev/pts/N.\n"
               "Numbers may be decimal or 0x hex. Default baud 1000000, timeout 20 ms.\n");
  return kExitUsage;
}

bool is_number(const char* text) {
  long v = 0;
  return number(text, -0x7FFFFFFF, 0x7FFFFFFF, v);
}

// What the command line asks, checked whole before the port is opened.
struct Command {
  std::string verb;
  long id = 0;
  long addr = 0, len = 0;  // read/write by address
  std::string name;        // read/write by name
  long value = 0;          // write by name, set-id's new ID, set-baud's rate
  long first = 0, last = dxl::kMaxId;
  double seconds = 0;  // monitor; 0 = until interrupted
  std::vector<uint8_t> data;
};

// Fills `c` from the words after the options; an error text, or "" when good.
std::string parse_command(const std::vector<const char*>& words, Command& c) {
  c.verb = words[0];
  const std::size_t n = words.size() - 1;
  auto arg = [&](std::size_t k) { return words[k + 1]; };
  auto id_arg = [&](long max) { return n >= 1 && number(arg(0), 0, max, c.id); };
  const std::string& v = c.verb;
  if (v == "scan") {
    if (n != 0 && n != 2) return "scan takes no arguments or FIRST LAST";
    if (n == 2 && (!number(arg(0), 0, dxl::kMaxId, c.first) || !number(arg(1), 0, dxl::kMaxId, c.last) ||
                   c.first > c.last))
      return "scan: FIRST and LAST are IDs 0-253, FIRST <= LAST";
  } else if (v == "ping" || v == "reset") {
    if (n != 1 || !id_arg(dxl::kBroadcastId)) return v + " takes an ID, 0-254";
  } else if (v == "info" || v == "version" || v == "dump") {
    if (n != 1 || !id_arg(dxl::kMaxId)) return v + " takes an ID, 0-253";
  } else if (v == "read") {
    if (n == 2 && id_arg(dxl::kMaxId) && !is_number(arg(1))) {
      c.name = arg(1);
    } else if (n != 3 || !id_arg(dxl::kMaxId) || !number(arg(1), 0, 255, c.addr) ||
               !number(arg(2), 1, dxl::kMaxReadLength, c.len)) {
      return "read takes ID (0-253) ADDR (0-255) LEN (1-64), or ID NAME";
    }
  } else if (v == "write") {
    if (n == 3 && id_arg(dxl::kBroadcastId) && !is_number(arg(1))) {
      c.name = arg(1);
      if (!number(arg(2), -0x7FFF, 0xFFFF, c.value)) return "write: VALUE must be a number";
      return "";
    }
    if (n < 3 || !id_arg(dxl::kBroadcastId) || !number(arg(1), 0, 255, c.addr))
      return "write takes ID (0-254) ADDR (0-255) BYTE..., or ID NAME VALUE";
    if (n - 2 > 250) return "write: at most 250 bytes";
    for (std::size_t k = 2; k < n; ++k) {
      long b = 0;
      if (!number(arg(k), 0, 255, b)) return "write: each BYTE is 0-255";
      c.data.push_back(static_cast<uint8_t>(b));
    }
  } else if (v == "set-id") {
    if (n != 2 || !id_arg(dxl::kMaxId) || !number(arg(1), 0, dxl::kMaxId, c.value))
      return "set-id takes ID NEW, both 0-253";
  } else if (v == "set-baud") {
    if (n != 2 || !id_arg(dxl::kMaxId) || !number(arg(1), 7844, 2000000, c.value))
      return "set-baud takes ID BPS, BPS 7844-2000000";
  } else if (v == "monitor") {
    long s = 0;
    if (n > 1 || (n == 1 && !number(arg(0), 1, 86400, s))) return "monitor takes SECONDS, 1-86400, or nothing";
    c.seconds = static_cast<double>(s);
  } else {
    return "unknown command " + v;
  }
  return "";
}

// Prints the outcome of a transaction; returns the exit status.
int report(const host::PortMaster& master, dxl::Result r, uint8_t id) {
  if (r != dxl::Result::kOk) {
    std::fprintf(stderr, "dxl: id %u: %s\n", id, tool::result_text(r));
    return kExitDevice;
  }
  uint8_t error = master.last_error();
  if (error != 0) {
    std::fprintf(stderr, "dxl: id %u: %s (error byte 0x%02X)\n", id, host::error_names_long(error).c_str(), error);
    return kExitDevice;
  }
  return kExitOk;
}

// The device at `id` by its model number; null (after saying why) when it
// does not answer or is no device these tables know.
const devtab::Device* identify(host::PortMaster& master, uint8_t id, int& status) {
  uint8_t b[2] = {};
  status = report(master, master.read(id, kModelAddress, 2, b), id);
  if (status != kExitOk) return nullptr;
  uint16_t model = static_cast<uint16_t>(b[0] | (b[1] << 8));
  const devtab::Device* d = devtab::find_device(model);
  if (!d) {
    std::fprintf(stderr, "dxl: id %u: model %u is not a device of this family; use ADDR and LEN\n", id, model);
    status = kExitDevice;
  }
  return d;
}

// "-152 (-1.52 deg)": the value, signed as the device's table says, and in its unit.
std::string value_text(const devtab::Device& d, const devtab::Row& r, const uint8_t* bytes) {
  std::string text = std::to_string(devtab::value_of(d, r, bytes));
  const std::string unit = devtab::unit_text(d, r, bytes);
  return unit.empty() ? text : text + " (" + unit + ")";
}

// Reads a device's whole table in reads of at most `max_read` bytes (its
// answer buffer: kMaxReadLength, less on the vision module).
int read_table(host::PortMaster& master, uint8_t id, unsigned size, unsigned max_read, std::vector<uint8_t>& table) {
  table.assign(size, 0);
  for (unsigned at = 0; at < size; at += max_read) {
    unsigned len = size - at < max_read ? size - at : max_read;
    int status = report(master, master.read(id, static_cast<uint8_t>(at), static_cast<uint8_t>(len), &table[at]), id);
    if (status != kExitOk) return status;
  }
  return kExitOk;
}

int cmd_scan(host::PortMaster& master, const Command& c) {
  uint8_t found = master.scan(static_cast<uint8_t>(c.first), static_cast<uint8_t>(c.last), [](uint8_t i, uint16_t model) {
    const devtab::Device* d = devtab::find_device(model);
    std::printf("id %u model %u%s%s\n", i, model, d ? " " : "", d ? d->name : "");
    std::fflush(stdout);
  });
  std::printf("%u found\n", found);
  return kExitOk;
}

int cmd_ping(host::PortMaster& master, uint8_t id) {
  dxl::Result r = master.ping(id);
  if (id == dxl::kBroadcastId) {
    std::printf("broadcast ping sent (never answered)\n");
    return kExitOk;
  }
  int status = report(master, r, id);
  if (status == kExitOk) std::printf("id %u ok\n", id);
  return status;
}

int cmd_info(host::PortMaster& master, uint8_t id) {
  uint8_t b[6] = {};
  int status = report(master, master.read(id, kModelAddress, sizeof b, b), id);
  if (status != kExitOk) return status;
  uint16_t model = static_cast<uint16_t>(b[0] | (b[1] << 8));
  const devtab::Device* d = devtab::find_device(model);
  std::printf("id %u\nmodel %u (%s)\nfirmware_version %u\nbaud_rate %u (%.0f bps)\nreturn_delay_time %u (%u us)\n",
              b[kIdAddress], model, d ? d->name : "not of this family", b[kVersionAddress], b[kBaudAddress],
              2000000.0 / (b[kBaudAddress] + 1), b[kDelayAddress], 2u * b[kDelayAddress]);
  return kExitOk;
}

int cmd_version(host::PortMaster& master, uint8_t id) {
  uint8_t b[3] = {};
  int status = report(master, master.read(id, kModelAddress, sizeof b, b), id);
  if (status != kExitOk) return status;
  const uint16_t model = static_cast<uint16_t>(b[0] | (b[1] << 8));
  const devtab::Device* d = devtab::find_device(model);
  std::printf("id %u firmware_version %u (model %u, %s)\n", id, b[kVersionAddress], model,
              d ? d->name : "not of this family");
  return kExitOk;
}

int cmd_read(host::PortMaster& master, const Command& c) {
  const uint8_t id = static_cast<uint8_t>(c.id);
  if (!c.name.empty()) {
    int status = kExitOk;
    const devtab::Device* d = identify(master, id, status);
    if (!d) return status;
    const devtab::Row* r = devtab::find_register(*d, c.name.c_str());
    if (!r) {
      std::fprintf(stderr, "dxl: %s has no register '%s' (dump lists them)\n", d->name, c.name.c_str());
      return kExitUsage;
    }
    uint8_t b[dxl::kMaxReadLength] = {};
    status = report(master, master.read(id, static_cast<uint8_t>(r->address), static_cast<uint8_t>(r->size), b), id);
    if (status != kExitOk) return status;
    if (r->size > 2) {  // a window (vision_fw's results): its bytes
      std::printf("id %u %s:", id, r->name);
      for (unsigned k = 0; k < r->size; ++k) std::printf(" %02X", b[k]);
      std::printf("\n");
    } else {
      std::printf("id %u %s %s\n", id, r->name, value_text(*d, *r, b).c_str());
    }
    return status;
  }
  uint8_t out[dxl::kMaxReadLength] = {};
  int status = report(master, master.read(id, static_cast<uint8_t>(c.addr), static_cast<uint8_t>(c.len), out), id);
  if (status != kExitOk) return status;
  std::printf("id %u addr %ld:", id, c.addr);
  for (long k = 0; k < c.len; ++k) std::printf(" %02X", out[k]);
  if (c.len == 1) std::printf(" (%u)", out[0]);
  if (c.len == 2) std::printf(" (%u)", static_cast<unsigned>(out[0] | (out[1] << 8)));
  std::printf("\n");
  return kExitOk;
}

// Writes `bytes` at `addr` and reports; a broadcast is never answered.
int write_bytes(host::PortMaster& master, uint8_t id, long addr, const std::vector<uint8_t>& bytes, bool say_ok = true) {
  dxl::Result r = master.write(id, static_cast<uint8_t>(addr), bytes.data(), static_cast<uint8_t>(bytes.size()));
  if (id == dxl::kBroadcastId) return kExitOk;
  int status = report(master, r, id);
  if (status == kExitOk && say_ok) std::printf("id %u ok\n", id);
  return status;
}

// A named register's write, checked against the table before it is sent
// (the device checks again: a range error changes nothing there either).
int write_register(host::PortMaster& master, uint8_t id, const char* name, long value, bool say_ok = true) {
  int status = kExitOk;
  // A broadcast has no one model to ask: the IDs' tables share addresses 0-5.
  const devtab::Device* d = id == dxl::kBroadcastId ? &devtab::kDevices[0] : identify(master, id, status);
  if (!d) return status;
  const devtab::Row* r = devtab::find_register(*d, name);
  if (!r) {
    std::fprintf(stderr, "dxl: %s has no register '%s' (dump lists them)\n", d->name, name);
    return kExitUsage;
  }
  if (!(r->flags & dxl::kWritable)) {
    std::fprintf(stderr, "dxl: %s is read-only\n", r->name);
    return kExitUsage;
  }
  if (value < r->min || value > r->max) {
    std::fprintf(stderr, "dxl: %s takes %ld-%ld, not %ld\n", r->name, r->min, r->max, value);
    return kExitUsage;
  }
  std::vector<uint8_t> bytes = {static_cast<uint8_t>(value & 0xFF)};
  if (r->size == 2) bytes.push_back(static_cast<uint8_t>((value >> 8) & 0xFF));
  return write_bytes(master, id, r->address, bytes, say_ok);
}

int cmd_dump(host::PortMaster& master, uint8_t id) {
  int status = kExitOk;
  const devtab::Device* d = identify(master, id, status);
  if (!d) return status;
  std::vector<uint8_t> table;
  status = read_table(master, id, d->table_size, d->max_read, table);
  if (status != kExitOk) return status;
  std::printf("id %u: %s, %u bytes\n", id, d->name, d->table_size);
  for (std::size_t i = 0; i < d->count; ++i) {
    const devtab::Row& r = d->rows[i];
    if (r.size > 2) {  // a window: its bytes
      std::printf("%3u %-28s", r.address, r.name);
      for (unsigned k = 0; k < r.size; ++k) std::printf(" %02X", table[r.address + k]);
      std::printf(" R\n");
      continue;
    }
    const std::string unit = devtab::unit_text(*d, r, &table[r.address]);
    const char* access = (r.flags & dxl::kWritable) ? "RW" : "R";
    std::printf("%3u %-28s %6ld %s", r.address, r.name, devtab::value_of(*d, r, &table[r.address]), access);
    if (!unit.empty()) std::printf("%*s%s", access[1] ? 2 : 3, "", unit.c_str());
    std::printf("\n");
  }
  return kExitOk;
}

int cmd_set_id(host::PortMaster& master, uint8_t id, uint8_t to) {
  if (id != to && master.ping(to) == dxl::Result::kOk) {
    std::fprintf(stderr, "dxl: id %u is taken: two devices would answer\n", to);
    return kExitDevice;
  }
  int status = write_register(master, id, "id", to, false);
  if (status != kExitOk) return status;
  status = report(master, master.ping(to), to);
  if (status == kExitOk) std::printf("id %u is now id %u\n", id, to);
  return status;
}

int cmd_set_baud(host::PortMaster& master, uint8_t id, long bps) {
  long n = std::lround(2000000.0 / bps) - 1;
  if (n < 0) n = 0;
  if (n > 254) n = 254;
  double actual = 2000000.0 / (n + 1);
  if (std::fabs(actual - bps) / bps > 0.03) {
    std::fprintf(stderr, "dxl: %ld bps is not 2000000 / (n + 1) within 3 %% (nearest %.0f)\n", bps, actual);
    return kExitUsage;
  }
  int status = write_register(master, id, "baud_rate", n, false);
  if (status == kExitOk)
    std::printf("id %u now talks at %.0f bps (baud_rate %ld): use --baud %.0f\n", id, actual, n, actual);
  return status;
}

// Every packet heard, one line each (host::packet_text, the bus monitor's
// format). A port has no direction: a packet from the ID an instruction
// just addressed (not a broadcast) is its status; any other is an instruction.
int cmd_monitor(host::SerialPort& port, double seconds) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  std::vector<uint8_t> p;
  int answer_from = -1;  // the ID whose status comes next, if any
  uint64_t packets = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  while (seconds <= 0 || elapsed() < seconds) {
    uint8_t byte = 0;
    if (!port.receive(byte, 100000)) {
      if (!p.empty()) std::printf("%10.3f ?? %zu bytes dropped (no more came)\n", elapsed() * 1e3, p.size());
      p.clear();
      continue;
    }
    p.push_back(byte);
    if (p.size() <= 2 && byte != dxl::kHeader) {
      std::printf("%10.3f ?? noise %02X\n", elapsed() * 1e3, byte);
      p.clear();
    } else if (p.size() == 3 && byte == dxl::kHeader) {
      p.pop_back();  // FF FF FF: the first was a spare one
    } else if (p.size() == 4 && byte < 2) {
      std::printf("%10.3f ?? bad length %u\n", elapsed() * 1e3, byte);
      p.clear();
    } else if (p.size() >= 4 && p.size() == 4u + p[3]) {
      bool status = answer_from == p[2];
      std::printf("%10.3f %s %s\n", elapsed() * 1e3, status ? "<-" : "->",
                  host::packet_text(p.data(), p.size(), !status).c_str());
      std::fflush(stdout);
      answer_from = (!status && p[2] != dxl::kBroadcastId) ? p[2] : -1;
      ++packets;
      p.clear();
    }
  }
  std::printf("%llu packets\n", static_cast<unsigned long long>(packets));
  return kExitOk;
}

int run(host::SerialPort& port, host::PortMaster& master, const Command& c) {
  const uint8_t id = static_cast<uint8_t>(c.id);
  if (c.verb == "scan") return cmd_scan(master, c);
  if (c.verb == "ping") return cmd_ping(master, id);
  if (c.verb == "info") return cmd_info(master, id);
  if (c.verb == "version") return cmd_version(master, id);
  if (c.verb == "read") return cmd_read(master, c);
  if (c.verb == "write")
    return c.name.empty() ? write_bytes(master, id, c.addr, c.data) : write_register(master, id, c.name.c_str(), c.value);
  if (c.verb == "dump") return cmd_dump(master, id);
  if (c.verb == "set-id") return cmd_set_id(master, id, static_cast<uint8_t>(c.value));
  if (c.verb == "set-baud") return cmd_set_baud(master, id, c.value);
  if (c.verb == "monitor") return cmd_monitor(port, c.seconds);
  dxl::Result r = master.factory_reset(id);  // reset
  if (id == dxl::kBroadcastId) return kExitOk;
  int status = report(master, r, id);
  if (status == kExitOk) std::printf("id %u reset to factory defaults\n", id);
  return status;
}

struct Options : tool::PortOptions {
  std::vector<const char*> command;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    // The option's value, or null when the command line ends first.
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "-h" || a == "--help") {
      usage(nullptr);
      return kExitOk;
    } else if (a == "--port" || a == "-p") {
      const char* v = value();
      if (!v) return usage("--port needs a device");
      o.port = v;
    } else if (a == "--baud" || a == "-b") {
      if (!number(value(), 1, 100000000, o.baud)) return usage("--baud needs a rate in bps");
    } else if (a == "--timeout") {
      if (!number(value(), 1, 10000, o.timeout_ms)) return usage("--timeout needs milliseconds, 1-10000");
    } else if (a == "--retries") {
      if (!number(value(), 0, 10, o.retries)) return usage("--retries needs 0-10");
    } else if (a.size() > 1 && a[0] == '-' && o.command.empty()) {
      return usage(("unknown option " + a).c_str());
    } else {
      o.command.push_back(argv[i]);
    }
  }
  if (o.port.empty()) return usage("no --port given");
  if (o.command.empty()) return usage("no command given");
  Command c;
  std::string why = parse_command(o.command, c);
  if (!why.empty()) return usage(why.c_str());

  host::SerialPort port;
  host::PortMaster master(port);
  std::string error;
  if (!tool::open_port(o, port, master, error)) {
    std::fprintf(stderr, "dxl: %s\n", error.c_str());
    return kExitUsage;
  }
  return run(port, master, c);
}

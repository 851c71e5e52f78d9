// What the cm5_os image (cm5_os/main.cpp) leaves in RAM for a debugger and
// the tests: mcu::instance<Cm5Report>(), on the AVR the symbol
// CM5_REPORT_SYMBOL, on the host Mcu::firmware_state<Cm5Report>().
// Widest fields first, so it is laid out without padding on the AVR and on
// x86-64 alike.
#pragma once
#include <stdint.h>

constexpr uint8_t kReportDevices = 8;
#define CM5_REPORT_SYMBOL "_ZN3mcu4port8InstanceI9Cm5ReportE6objectE"

struct Cm5Report {
  uint32_t cycles;         // control cycles: SYNC_WRITEs of the goals sent
  uint32_t reads_ok;       // the sensor thread's reads answered
  uint32_t reads_failed;   // reads of found devices not answered (timeouts, bad checksums)
  uint32_t io_reads_ok;    // the IO board's foot contacts and IMU read
  uint16_t models[kReportDevices];    // of the devices found, in scan order
  uint16_t position[kReportDevices];  // their present position (servos), last read
  uint16_t vision_timeouts;  // reads of the vision module (not on the bus: timeouts)
  uint16_t stack_used[8];    // os::stack_used of each thread, refreshed by the sensor thread
  int16_t io_pitch;
  int16_t io_roll;
  uint8_t ids[kReportDevices];     // found by the scan
  uint8_t errors[kReportDevices];  // the error byte of each one's last status
  uint8_t found;                   // devices the scan found
  uint8_t scan_done;
  uint8_t vision_result;  // dxl::Result of the last vision read
  uint8_t io_foot_contact;
  uint8_t spare[2];  // to a multiple of 4: x86-64 pads there
};
static_assert(sizeof(Cm5Report) == 16 + 16 + 16 + 2 + 16 + 4 + 8 + 8 + 4 + 2, "no padding");

// The run-length encoding of one line of colour classes (thesis 10.2.1,
// figure 10.4: the RLE buffer), the first step of region growing. One
// contract, two backends picked by the build: vision_fw/avr (assembly that
// skips the 4-pixel blocks READ Line found uniform, below) and vision_fw/host
// (the same runs in C, by a plain scan); the simavr tests hold the chip's
// regions equal to the host build's.
#pragma once
#include <stdint.h>
#include "regions.hpp"

namespace vision_fw {

// Encodes the kImageWidth classes at `classes` into `runs` (room for
// kMaxRunsPerLine), left to right: each run of equal known (non-zero)
// classes as {start, length, object, kNoRegion}; runs of class 0 are not
// stored. Runs past kMaxRunsPerLine are counted in `dropped` (saturating at
// 255). Returns the runs stored.
uint8_t encode_line(Run* runs, const uint8_t* classes, uint8_t& dropped);

// READ Line's block hints (the AVR's; docs/vision_fw.md, "Region growing").
// The line in 40 blocks of 4 pixels; hint j (block 4j..4j+3) is the status
// register after comparing each of the block's pixels with the one before
// it: bit 1 (Z) set when all four equal pixel 4j - 1, so the run there goes
// on through the block. Bit 7 (I) is clear (READ Line runs with interrupts
// off), and hint 40, after the last block, is kHintEnd. Hints 1..40 are all
// the AVR's encoder reads (block 0 it scans), hints -1 and 0 are written
// but meaningless. They live in the run buffer the encoder is about to
// fill, which is free until then: hint j at byte kHintsOffset + j. Runs
// 0..9 (bytes 0..39) leave hints 1..40 whole; before it stores run 10 the
// encoder scans the rest of the line pixel by pixel.
constexpr uint8_t kHintBlock = 4;
constexpr uint8_t kHintCount = kImageWidth / kHintBlock;  // blocks 0..39
constexpr uint8_t kHintEnd = 0x80;                        // Z clear, I set: no status register reads so
constexpr uint8_t kHintsOffset = 39;
constexpr uint8_t kRunsUnderHints = kHintsOffset / sizeof(Run) + 1;  // runs 0..9 end at or before byte 39
static_assert(kHintsOffset >= 1 && kHintsOffset + kHintCount + 1 <= sizeof(Run) * kMaxRunsPerLine,
              "hints -1 .. 40 fit the run buffer");
static_assert(kRunsUnderHints * sizeof(Run) <= kHintsOffset + 1, "runs 0..9 write no hint the encoder reads");
inline uint8_t* line_hints(Run* runs) { return reinterpret_cast<uint8_t*>(runs) + kHintsOffset; }

}  // namespace vision_fw

// The run-length encoding of one line of colour classes (thesis 10.2.1,
// figure 10.4: the RLE buffer), the first step of region growing. One
// contract, two backends picked by the build: vision_fw/avr (the scan in
// assembly, 4 cycles a pixel) and vision_fw/host (the same runs in C); the
// simavr tests hold the chip's regions equal to the host build's.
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

}  // namespace vision_fw

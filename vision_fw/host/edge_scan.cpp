// The edges' pixel parts on the host, in C: the scan (eq. 10.3 block by
// block) and the direction look-up (eq. 10.4); vision_fw/avr/edge_scan.cpp
// has both in assembly.
#include "edges.hpp"

#include <string.h>

namespace vision_fw {
namespace {

uint8_t absdiff(uint8_t a, uint8_t b) { return static_cast<uint8_t>(a > b ? a - b : b - a); }

// |Gx| + |Gy| = |a - d| + |b - c| of one channel (edges.cpp's cross).
uint8_t cross(uint8_t a, uint8_t b, uint8_t c, uint8_t d) { return static_cast<uint8_t>(absdiff(a, d) + absdiff(b, c)); }

uint8_t abs8(int8_t v) { return static_cast<uint8_t>(v < 0 ? -v : v); }

// The packed lines (edges.hpp): pixel x's Y is byte x's high nibble, pair
// p's Cb byte 2p's low nibble and its Cr byte 2p + 1's.
uint8_t luma(const uint8_t* packed, uint8_t x) { return static_cast<uint8_t>(packed[x] >> 4); }
uint8_t chroma(const uint8_t* packed, uint8_t i) { return static_cast<uint8_t>(packed[i] & 0x0F); }

struct Gradient {
  int8_t gx, gy;  // eqs. 10.1, 10.2 of the channel with the largest magnitude
};

// One channel's Roberts cross on a = top left, b = top right, c = bottom
// left, d = bottom right: Gx = a - d, Gy = b - c (eqs. 10.1, 10.2); the
// channel of the largest |Gx| + |Gy| gives the direction (the first of
// equals: Y, then Cr, then Cb).
inline void cross(Gradient& g, uint8_t& best, uint8_t a, uint8_t b, uint8_t c, uint8_t d) {
  int8_t gx = static_cast<int8_t>(a - d), gy = static_cast<int8_t>(b - c);
  uint8_t m = static_cast<uint8_t>(abs8(gx) + abs8(gy));
  if (m > best) best = m, g.gx = gx, g.gy = gy;
}

// The 2x2 block of pixels x, x + 1 in the line above and this one, on Y,
// Cr and Cb (a pixel pair shares its Cr and Cb: within a pair only Y
// changes). Its magnitude (eq. 10.3) is edge_scan's.
Gradient gradient(const uint8_t* above, const uint8_t* line, uint8_t x) {
  Gradient g = {0, 0};
  uint8_t best = 0;
  const uint8_t x1 = static_cast<uint8_t>(x + 1);
  const uint8_t c0 = static_cast<uint8_t>(x & 0xFE), c1 = static_cast<uint8_t>(x1 & 0xFE);  // the pairs' Cb bytes
  cross(g, best, luma(above, x), luma(above, x1), luma(line, x), luma(line, x1));
  cross(g, best, chroma(above, static_cast<uint8_t>(c0 + 1)), chroma(above, static_cast<uint8_t>(c1 + 1)),
        chroma(line, static_cast<uint8_t>(c0 + 1)), chroma(line, static_cast<uint8_t>(c1 + 1)));
  cross(g, best, chroma(above, c0), chroma(above, c1), chroma(line, c0), chroma(line, c1));
  return g;
}

// The image gradient's direction from the Roberts pair: d/dx = (Gy - Gx) / 2,
// d/dy (up) = (Gx + Gy) / 2, eq. 10.4's rotation by pi/4.
uint8_t direction_of_cross(const Gradient& g) {
  return edge_direction(static_cast<int8_t>(g.gy - g.gx), static_cast<int8_t>(g.gx + g.gy));
}

}  // namespace

uint8_t edge_point_direction(const uint8_t* above, const uint8_t* line, uint8_t x) {
  return direction_of_cross(gradient(above, line, x));
}

uint8_t edge_direction(int8_t dx, int8_t dy) {
  const uint8_t ax = static_cast<uint8_t>(dx < 0 ? -dx : dx), ay = static_cast<uint8_t>(dy < 0 ? -dy : dy);
  uint8_t q = 0;  // the bin within the quadrant, 0..4: the borders below the angle
  for (uint16_t tan : kEdgeBorderTan)
    if (static_cast<uint16_t>(ay * 64u) > static_cast<uint16_t>(tan * ax)) ++q;
  if (dy < 0) q = static_cast<uint8_t>(-q);  // below the x axis: clockwise
  if (dx < 0) q = static_cast<uint8_t>(8 - q);
  return static_cast<uint8_t>(q & (kEdgeDirections - 1));
}

void edge_scan(const uint8_t* above, const uint8_t* line, uint8_t threshold, uint8_t* points) {
  memset(points, 0, kEdgePointBytes);
  for (uint8_t x = 0; x < kImageWidth - 1; ++x) {
    const uint8_t x1 = static_cast<uint8_t>(x + 1);
    const uint8_t c0 = static_cast<uint8_t>(x & 0xFE), c1 = static_cast<uint8_t>(x1 & 0xFE);  // the pairs' Cb bytes
    uint8_t m = cross(above[x] >> 4, above[x1] >> 4, line[x] >> 4, line[x1] >> 4);
    for (uint8_t c = 0; c < 2; ++c)  // Cb, then Cr
      m = static_cast<uint8_t>(m + cross(above[c0 + c] & 0x0F, above[c1 + c] & 0x0F, line[c0 + c] & 0x0F, line[c1 + c] & 0x0F));
    if (m >= threshold) points[x >> 3] = static_cast<uint8_t>(points[x >> 3] | 1 << (x & 7));
  }
}

}  // namespace vision_fw

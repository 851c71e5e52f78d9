// Thesis 10.2.1 and figure 10.4: run-length encoding, logical merge within a
// line through father pointers, physical merge after it, a free-region
// FILO, finished regions moved to the results.
#include "regions.hpp"

#include "colour_lut.hpp"
#include "run_encoder.hpp"

#include <string.h>

namespace vision_fw {
namespace {

constexpr uint8_t kInUse = kRegionInUse;
constexpr uint8_t kTouched = kRegionTouched;

// The pointer, its value hidden from the optimiser. With LTO avr-gcc knows
// the state's static address and reaches each field of regions[i] as that
// address plus i x 15, recomputed at every access (add_run's updates took
// some 180 cycles a run); a pointer it cannot fold stays in Y or Z and
// each field is one ldd/std with a displacement.
template <typename T>
inline T* in_register(T* p) {
#if defined(__AVR__)
  asm("" : "+b"(p));
#endif
  return p;
}

uint8_t root_of(const RegionState& s, uint8_t index) {
  // Fathers always lead to a root in fewer than kMaxRegions steps; the bound
  // keeps a corrupted chain from hanging the frame.
  for (uint8_t steps = 0; steps < kMaxRegions && s.regions[index].father != index; ++steps) {
    index = s.regions[index].father;
  }
  return index;
}

// The free regions are a FILO linked through their father field (free
// ones have no father), so the list costs no RAM of its own.
void free_region(RegionState& s, uint8_t index) {
  Region* r = in_register(&s.regions[index]);
  r->flags = 0;
  r->father = s.free_head;
  s.free_head = index;
  ++s.free_count;
}

uint8_t new_region(RegionState& s, uint8_t object) {
  uint8_t index = s.free_head;
  if (index >= kMaxRegions) return kNoRegion;
  Region* r = in_register(&s.regions[index]);
  s.free_head = r->father;
  --s.free_count;
  r->father = index;
  r->object = object;
  r->pixels = 0;
  r->sum_x = 0;
  r->sum_y = 0;
  r->x_min = 0xFF;
  r->x_max = 0;
  r->y_min = 0xFF;
  r->y_max = 0;
  r->flags = kInUse;
  return index;
}

// The products are 8 x 8 bits (one `mul` each on the AVR): length - 1 is
// kept in 8 bits, every operand below 256.
void add_run(Region& region, uint8_t start, uint8_t length, uint8_t y) {
  Region* r = in_register(&region);
  const uint8_t before_last = static_cast<uint8_t>(length - 1);
  const uint8_t last = static_cast<uint8_t>(start + before_last);
  r->pixels = static_cast<uint16_t>(r->pixels + length);
  // x = start .. last: length x start + length (length - 1) / 2
  r->sum_x += static_cast<uint16_t>(static_cast<uint16_t>(length * start) +
                                    (static_cast<uint16_t>(length * before_last) >> 1));
  r->sum_y += static_cast<uint16_t>(length * y);
  if (start < r->x_min) r->x_min = start;
  if (last > r->x_max) r->x_max = last;
  if (y < r->y_min) r->y_min = y;
  if (y > r->y_max) r->y_max = y;
  r->flags = static_cast<uint8_t>(r->flags | kTouched);
}

void absorb(Region& into_ref, const Region& from_ref) {
  Region* into = in_register(&into_ref);
  const Region* from = in_register(&from_ref);
  into->pixels = static_cast<uint16_t>(into->pixels + from->pixels);
  into->sum_x += from->sum_x;
  into->sum_y += from->sum_y;
  if (from->x_min < into->x_min) into->x_min = from->x_min;
  if (from->x_max > into->x_max) into->x_max = from->x_max;
  if (from->y_min < into->y_min) into->y_min = from->y_min;
  if (from->y_max > into->y_max) into->y_max = from->y_max;
  into->flags = static_cast<uint8_t>(into->flags | (from->flags & kTouched));
}

// sum / count for a quotient below 256 (a centroid: x < 160, y < 120):
// eight steps of restoring division, in 24 bits. On the AVR some 150 cycles where
// libgcc's 32-bit division takes about 600, twice a region finished; a
// line where a few noise specks end took 9,000 cycles with it.
uint8_t small_quotient(mcu::uint24 sum, uint16_t count) {
  mcu::uint24 step = static_cast<mcu::uint24>(count) << 8;  // count < 19,200: below 2^24
  uint8_t quotient = 0;
  for (uint8_t bit = 0x80; bit != 0; bit = static_cast<uint8_t>(bit >> 1)) {
    step >>= 1;
    if (sum >= step) {
      sum -= step;
      quotient = static_cast<uint8_t>(quotient | bit);
    }
  }
  return quotient;
}

// The result list keeps the kMaxResults largest regions of the frame: when
// it is full a finished region replaces the smallest kept one if it has
// more pixels (a tie keeps the earlier one).
void report(RegionState& s, const Region& region) {
  const Region* r = in_register(&region);
  const uint16_t pixels = r->pixels;
  if (pixels == 0 || pixels < s.min_pixels) return;
  RegionResult* out = in_register(&s.results[s.result_count]);
  if (s.result_count >= kMaxResults) {
    const RegionResult* kept = in_register(s.results);
    out = s.results;
    uint16_t smallest = kept->pixels;
    for (uint8_t i = 1; i < kMaxResults; ++i) {
      ++kept;
      if (kept->pixels < smallest) {
        smallest = kept->pixels;
        out = s.results + i;
      }
    }
    if (pixels <= smallest) return;
    out = in_register(out);
  } else {
    ++s.result_count;
  }
  uint16_t half = pixels >> 1;
  out->object = r->object;
  out->pixels = pixels;
  out->centroid_x = small_quotient(r->sum_x + half, pixels);
  out->centroid_y = small_quotient(r->sum_y + half, pixels);
  out->x_min = r->x_min;
  out->x_max = r->x_max;
  out->y_min = r->y_min;
  out->y_max = r->y_max;
}

// Connects each run to the overlapping runs of the same object in the line
// before (4-connectivity); a run touching two regions merges them
// logically: the first one's root gets the second as its father. Returns
// whether any logical merge happened (else the physical merge has nothing
// to do).
__attribute__((noinline, optimize("O2"))) bool connect_runs(RegionState& s, Run* runs, uint8_t count, const Run* above,
                                                  uint8_t above_count) {
  bool merged = false;
  const Run* const above_end = above + above_count;
  const Run* first_above = above;
  Region* const regions = in_register(s.regions);
  const uint8_t y = s.line;
  for (Run* run = runs; run != runs + count; ++run) {
    const uint8_t start = run->start;
    const uint8_t length = run->length;
    const uint8_t last = static_cast<uint8_t>(start + length - 1);
    const uint8_t object = run->object;
    // 8-bit ends: start + length <= 160.
    while (first_above != above_end && static_cast<uint8_t>(first_above->start + first_above->length) <= start)
      ++first_above;
    uint8_t region = kNoRegion;
    for (const Run* k = first_above; k != above_end && k->start <= last; ++k) {
      if (k->object != object || k->region == kNoRegion) continue;
      uint8_t root = root_of(s, k->region);
      if (region == kNoRegion) {
        region = root;
      } else {
        uint8_t own = root_of(s, region);
        if (own != root) {
          regions[own].father = root;
          merged = true;
        }
      }
    }
    if (region == kNoRegion) {
      region = new_region(s, object);
      if (region == kNoRegion) {
        if (s.dropped_regions != 0xFF) ++s.dropped_regions;
        continue;
      }
    }
    run->region = region;
    add_run(regions[region], start, length, y);
  }
  return merged;
}

// After the line: every merged region goes into its root and is freed
// (physical merge; only after a logical merge: otherwise every region in
// use is a root and every run points at one); a root no run of this line
// touched is finished. The regions in use before the line are those of
// the line before's runs (the untouched ones were finished then), so only
// they can finish now: they are visited through those runs (in their
// order, x), and the touched marks are cleared through this line's runs -
// not a pass over all 20 regions every line (some 400 cycles).
__attribute__((noinline, optimize("O2"))) void close_line(RegionState& s, Run* runs, uint8_t count, const Run* above,
                                          uint8_t above_count, bool merged) {
  if (merged) {
    for (uint8_t i = 0; i < kMaxRegions; ++i) {
      if (s.regions[i].flags & kInUse) s.regions[i].father = root_of(s, i);
    }
    for (uint8_t i = 0; i < count; ++i) {
      if (runs[i].region != kNoRegion) runs[i].region = s.regions[runs[i].region].father;
    }
    for (uint8_t i = 0; i < kMaxRegions; ++i) {
      Region& r = s.regions[i];
      if ((r.flags & kInUse) && r.father != i) {
        absorb(s.regions[r.father], r);
        free_region(s, i);
      }
    }
  }
  for (const Run* k = above; k != above + above_count; ++k) {
    const uint8_t i = k->region;
    if (i == kNoRegion) continue;
    Region* r = in_register(&s.regions[i]);
    // In use and untouched; a region merged away this line is free already.
    if ((r->flags & (kInUse | kTouched)) != kInUse) continue;
    report(s, *r);
    free_region(s, i);
  }
  for (const Run* run = runs; run != runs + count; ++run) {
    if (run->region != kNoRegion) s.regions[run->region].flags = kInUse;
  }
}

}  // namespace

void regions_begin_frame(RegionState& s, const RegionSettings& settings) {
  memset(&s, 0, sizeof s);
  s.min_pixels = settings.min_pixels;
  // FILO: index 0 comes out first.
  for (uint8_t i = 0; i < kMaxRegions; ++i) s.regions[i].father = static_cast<uint8_t>(i + 1 < kMaxRegions ? i + 1 : kNoRegion);
  s.free_head = 0;
  s.free_count = kMaxRegions;
}

void regions_add_line(RegionState& s, const uint8_t* classes) {
  if (s.line >= kImageHeight) return;
  uint8_t now = static_cast<uint8_t>(s.previous ^ 1);
  uint8_t count = encode_line(s.runs[now], classes, s.dropped_runs);
  s.run_count[now] = count;
  const Run* above = s.runs[s.previous];
  const uint8_t above_count = s.run_count[s.previous];
  bool merged = connect_runs(s, s.runs[now], count, above, above_count);
  close_line(s, s.runs[now], count, above, above_count, merged);
  s.previous = now;
  ++s.line;
}

void regions_end_frame(RegionState& s) {
  for (uint8_t i = 0; i < kMaxRegions; ++i) {
    if (s.regions[i].flags & kInUse) {
      report(s, s.regions[i]);
      free_region(s, i);
    }
  }
  s.run_count[0] = 0;
  s.run_count[1] = 0;
  s.line = kImageHeight;
}

}  // namespace vision_fw

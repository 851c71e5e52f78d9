// Thesis 10.2.1 and figure 10.4: run-length encoding, logical merge within a
// line through father pointers, physical merge after it, a free-region
// FILO, finished regions moved to the results.
#include "regions.hpp"

#include "colour_lut.hpp"
#include "in_register.hpp"
#include "run_encoder.hpp"

#include <stddef.h>

namespace vision_fw {
namespace {

constexpr uint8_t kInUse = kRegionInUse;

// in_register (in_register.hpp): regions[i]'s fields through Y or Z.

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

void absorb(Region& into_ref, const Region& from_ref) {
#if defined(__AVR__)
  // In assembly: avr-gcc's C took 160 B of flash (each field through a
  // spilled pointer). The 8 bytes of pixels, sum_x and sum_y as one carry
  // chain: no field's sum carries out of it (pixels <= 19,200, sums < 2^24).
  static_assert(offsetof(Region, pixels) == 2 && offsetof(Region, sum_x) == 4 && offsetof(Region, sum_y) == 7 &&
                    offsetof(Region, x_min) == 10 && offsetof(Region, flags) == 14,
                "absorb's assembly walks a region's fields in this order");
  Region* into = &into_ref;
  const Region* from = &from_ref;
  uint8_t n, a, b;
  asm volatile(
      "adiw r30, 2\n\t"
      "adiw r26, 2\n\t"
      "ldi %[n], 8\n\t"
      "clc\n"
      "1:\n\t"
      "ld %[a], X+\n\t"
      "ld %[b], Z\n\t"
      "adc %[b], %[a]\n\t"
      "st Z+, %[b]\n\t"
      "dec %[n]\n\t"  // the carry stays
      "brne 1b\n\t"
      "ldi %[n], 0x25\n"  // x_min, x_max, y_min, y_max, flags (the later stamp): the set bits
      "2:\n\t"             // say the least is kept, the clear ones the largest; bit 5 the end
      "ld %[a], X+\n\t"
      "ld %[b], Z\n\t"
      "lsr %[n]\n\t"
      "brcc 3f\n\t"
      "cp %[a], %[b]\n\t"
      "brsh 4f\n\t"
      "st Z, %[a]\n\t"
      "rjmp 4f\n"
      "3:\n\t"
      "cp %[b], %[a]\n\t"
      "brsh 4f\n\t"
      "st Z, %[a]\n"
      "4:\n\t"
      "adiw r30, 1\n\t"
      "cpi %[n], 1\n\t"
      "brne 2b"
      : "+z"(into), "+x"(from), [n] "=&d"(n), [a] "=&r"(a), [b] "=&r"(b)
      :
      : "memory");
#else
  Region* into = in_register(&into_ref);
  const Region* from = in_register(&from_ref);
  into->pixels = static_cast<uint16_t>(into->pixels + from->pixels);
  into->sum_x += from->sum_x;
  into->sum_y += from->sum_y;
  if (from->x_min < into->x_min) into->x_min = from->x_min;
  if (from->x_max > into->x_max) into->x_max = from->x_max;
  if (from->y_min < into->y_min) into->y_min = from->y_min;
  if (from->y_max > into->y_max) into->y_max = from->y_max;
  if (from->flags > into->flags) into->flags = from->flags;  // the later stamp: touched if either was
#endif
}

// sum / count for a quotient below 256 (a centroid: x < 160, y < 120):
// eight steps of restoring division, in 24 bits. On the AVR some 150 cycles where
// libgcc's 32-bit division takes about 600, twice a region finished; a
// line where a few noise specks end took 9,000 cycles with it.
inline __attribute__((always_inline)) uint8_t small_quotient(mcu::uint24 sum, uint16_t count) {
#if defined(__AVR__)
  // The same quotient by shifting the sum into a 16-bit remainder (below
  // count, so 2 x count < 2^16 never overflows it): 11 cycles a bit, not 16.
  uint8_t quotient = static_cast<uint8_t>(sum);
  uint16_t rest = static_cast<uint16_t>(sum >> 8);  // < count: the quotient is below 256
  uint8_t bits;
  asm("ldi %[bits], 8\n"
      "1:\n\t"
      "lsl %[q]\n\t"
      "rol %A[rest]\n\t"
      "rol %B[rest]\n\t"
      "cp %A[rest], %A[count]\n\t"
      "cpc %B[rest], %B[count]\n\t"
      "brlo 2f\n\t"
      "sub %A[rest], %A[count]\n\t"
      "sbc %B[rest], %B[count]\n\t"
      "ori %[q], 1\n"
      "2:\n\t"
      "dec %[bits]\n\t"
      "brne 1b"
      : [q] "+d"(quotient), [rest] "+r"(rest), [bits] "=&d"(bits)
      : [count] "r"(count));
  return quotient;
#else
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
#endif
}

// The result list keeps the kMaxResults largest regions of the frame: when
// it is full a finished region replaces the smallest kept one if it has
// more pixels (a tie keeps the earlier one). Called for a region of at
// least min_pixels (report(): the busy view's noise specks, two thirds of
// the regions finished, cost no call).
__attribute__((noinline)) void keep_result(RegionState& s, const Region& region) {
  const Region* r = in_register(&region);
  const uint16_t pixels = r->pixels;
  RegionResult* out = in_register(&s.results[s.result_count]);
  if (s.result_count >= kMaxResults) {
    out = s.results;
    uint16_t smallest = out->pixels;
#if defined(__AVR__)
    // In assembly, 12 cycles a kept region (avr-gcc's C: 20).
    static_assert(sizeof(RegionResult) == 9 && offsetof(RegionResult, pixels) == 1, "the search's offsets");
    const RegionResult* kept = s.results;
    uint8_t left, low, high;
    asm("ldi %[left], %[others]\n"
        "1:\n\t"
        "adiw r30, 9\n\t"
        "ldd %[low], Z+1\n\t"
        "ldd %[high], Z+2\n\t"
        "cp %[low], %A[smallest]\n\t"
        "cpc %[high], %B[smallest]\n\t"
        "brsh 2f\n\t"  // a tie keeps the earlier
        "mov %A[smallest], %[low]\n\t"
        "mov %B[smallest], %[high]\n\t"
        "movw %[out], r30\n"
        "2:\n\t"
        "dec %[left]\n\t"
        "brne 1b"
        : [out] "+r"(out), [smallest] "+r"(smallest), "+z"(kept), [left] "=&d"(left), [low] "=&r"(low),
          [high] "=&r"(high)
        : [others] "M"(kMaxResults - 1)
        : "memory");
#else
    const RegionResult* kept = in_register(s.results);
    for (uint8_t i = 1; i < kMaxResults; ++i) {
      ++kept;
      if (kept->pixels < smallest) {
        smallest = kept->pixels;
        out = s.results + i;
      }
    }
#endif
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

// s.min_pixels is at least 1 (regions_begin_frame), so an empty region is
// never kept either.
inline void report(RegionState& s, const Region& region) {
  if (region.pixels >= s.min_pixels) keep_result(s, region);
}

// Connects each run to the overlapping runs of the same object in the line
// before (4-connectivity); a run touching two regions merges them
// logically: the first one's root gets the second as its father. Returns
// whether any logical merge happened (else the physical merge has nothing
// to do). A run that finds no region takes a new one from the free FILO
// and is added to its region's statistics.
#if defined(__AVR__)
// On the AVR in assembly (the C below, for the host, is the same steps):
// avr-gcc's own took some 240 cycles a run, spilling its pointers; here
// Y walks the runs, Z the line before's (then the region a run goes into,
// added to with ldd/std), X the father chains, some 150 a run. A region
// is regions + 15 x index (one mul). The free FILO's head and count
// follow the regions; the dropped counter lies past the results. The
// line before's runs end within 160 bytes of where they start, so their
// end is told by its low byte. Every run of the line before points at a
// root (close_line's physical merge), so until this line's first logical
// merge a region above is its own root: no chain is followed.
static_assert(sizeof(Region) == 15 && offsetof(Region, father) == 0 && offsetof(Region, object) == 1 &&
                  offsetof(Region, pixels) == 2 && offsetof(Region, sum_x) == 4 && offsetof(Region, sum_y) == 7 &&
                  offsetof(Region, x_min) == 10 && offsetof(Region, x_max) == 11 && offsetof(Region, y_min) == 12 &&
                  offsetof(Region, y_max) == 13 && offsetof(Region, flags) == 14,
              "connect_runs' assembly addresses a region's fields by these offsets");
static_assert(offsetof(RegionState, free_head) == offsetof(RegionState, regions) + sizeof(Region) * kMaxRegions &&
                  offsetof(RegionState, free_count) == offsetof(RegionState, free_head) + 1,
              "connect_runs' assembly finds the free FILO right after the regions");
static_assert(kInUse == 1 && kNoRegion == 0xFF && kMaxRegions == 20, "the assembly's constants");
inline __attribute__((always_inline)) bool connect_runs(RegionState& s, Run* runs, uint8_t count_in, const Run* above,
                                                         uint8_t above_count) {
  if (count_in == 0) return false;
  // Every operand in a register of its own, so that the assembly can sit in
  // the frame loop (no call, no saving of ten registers a line): the runs
  // go through Y, saved and restored in the assembly, so no operand may be
  // given r28 or r29.
  register uint8_t count asm("r19") = count_in;
  register const Run* first_above asm("r20") = above;
  register uint8_t above_end asm("r4") = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(above + above_count));
  register Region* regions asm("r6") = s.regions;
  register uint8_t merged asm("r22") = 0;
  register uint8_t y asm("r5") = s.line;
  register uint8_t stamp asm("r8") = region_stamp(s.line);
  register uint8_t fifteen asm("r9") = 15;
  register Run* chain asm("r26") = runs;
  register uint8_t start asm("r23");
  register uint8_t last asm("r24");
  register uint8_t object asm("r25");
  register uint8_t region asm("r16");
  register uint8_t t asm("r17");
  register uint8_t u asm("r18");
  register uint16_t acc asm("r2");
  asm volatile(
      "push r28\n\t"
      "push r29\n\t"
      "movw r28, r26\n"  // the runs: Y
      "1:\n\t"  // ---- a run: Y
      "ld %[start], Y\n\t"
      "ldd %[last], Y+1\n\t"
      "add %[last], %[start]\n\t"
      "dec %[last]\n\t"  // start + length - 1
      "ldd %[object], Y+2\n\t"
      "movw r30, %[first]\n"
      "2:\n\t"  // skip the runs above that end before this one starts
      "cp r30, %[above_end]\n\t"
      "breq 3f\n\t"
      "ld %[t], Z\n\t"
      "ldd %[u], Z+1\n\t"
      "add %[t], %[u]\n\t"  // their end, 8 bits: <= 160
      "cp %[start], %[t]\n\t"
      "brlo 3f\n\t"
      "adiw r30, 4\n\t"
      "rjmp 2b\n"
      "3:\n\t"
      "movw %[first], r30\n\t"
      "ldi %[region], 0xFF\n"
      "4:\n\t"  // each run above that overlaps: Z
      "cp r30, %[above_end]\n\t"
      "breq 6f\n\t"
      "ld %[t], Z\n\t"
      "cp %[last], %[t]\n\t"
      "brlo 6f\n\t"  // it starts past this run
      "ldd %[t], Z+2\n\t"
      "cp %[t], %[object]\n\t"
      "brne 5f\n\t"
      "ldd %[t], Z+3\n\t"
      "cpi %[t], 0xFF\n\t"
      "breq 5f\n\t"
      "tst %[merged]\n\t"  // no merge in this line yet: every region is a root
      "breq 32f\n\t"
      "rcall 20f\n"  // t = its root
      "32:\n\t"
      "cpi %[region], 0xFF\n\t"
      "brne 7f\n\t"
      "mov %[region], %[t]\n\t"
      "adiw r30, 4\n\t"  // 5's step here: a jump less for a run's first region
      "rjmp 4b\n"
      "7:\n\t"  // a second region: merge logically
      "mov %A[acc], %[t]\n\t"
      "mov %[t], %[region]\n\t"
      "tst %[merged]\n\t"
      "breq 33f\n\t"
      "rcall 20f\n"  // t = the first one's root
      "33:\n\t"
      "cp %[t], %A[acc]\n\t"
      "breq 5f\n\t"
      "mul %[t], %[fifteen]\n\t"
      "movw r26, r0\n\t"
      "add r26, %A[regions]\n\t"
      "adc r27, %B[regions]\n\t"
      "clr r1\n\t"
      "st X, %A[acc]\n\t"  // its father: the other root
      "inc %[merged]\n"
      "5:\n\t"
      "adiw r30, 4\n\t"
      "rjmp 4b\n"
      "6:\n\t"
      "ldd %[t], Y+1\n\t"  // length
      "mov %[u], %[t]\n\t"
      "dec %[u]\n\t"
      "mul %[u], %[t]\n\t"
      "movw %[acc], r0\n\t"
      "lsr %B[acc]\n\t"
      "ror %A[acc]\n\t"  // length (length - 1) / 2
      "mul %[t], %[start]\n\t"
      "add %A[acc], r0\n\t"
      "adc %B[acc], r1\n\t"  // + length x start: the sum of x over the run
      "clr r1\n\t"
      "cpi %[region], 0xFF\n\t"
      "brne 8f\n\t"  // a region above (one branch: 8 is in its reach, 580 cycles a frame)
      // no region above: one from the free FILO
      "movw r30, %[regions]\n\t"
      "subi r30, lo8(-(%[free_head]))\n\t"
      "sbci r31, hi8(-(%[free_head]))\n\t"
      "ld %[region], Z\n\t"
      "cpi %[region], 20\n\t"
      "brsh 9f\n\t"
      "mul %[region], %[fifteen]\n\t"
      "movw r26, r0\n\t"
      "add r26, %A[regions]\n\t"
      "adc r27, %B[regions]\n\t"
      "clr r1\n\t"
      "ld %[u], X\n\t"
      "st Z, %[u]\n\t"  // the head: the next free one
      "ldd %[u], Z+1\n\t"
      "dec %[u]\n\t"
      "std Z+1, %[u]\n\t"
      "movw r30, r26\n\t"
      // a root of its own with this run's statistics (no sums to add to)
      "st Z, %[region]\n\t"
      "std Z+1, %[object]\n\t"
      "std Y+3, %[region]\n\t"
      "std Z+2, %[t]\n\t"
      "std Z+3, __zero_reg__\n\t"  // pixels
      "std Z+4, %A[acc]\n\t"
      "std Z+5, %B[acc]\n\t"
      "std Z+6, __zero_reg__\n\t"  // sum_x
      "mul %[t], %[y]\n\t"
      "std Z+7, r0\n\t"
      "std Z+8, r1\n\t"
      "clr r1\n\t"
      "std Z+9, __zero_reg__\n\t"  // sum_y
      "std Z+10, %[start]\n\t"
      "std Z+11, %[last]\n\t"
      "std Z+12, %[y]\n\t"
      "std Z+13, %[y]\n\t"
      "std Z+14, %[stamp]\n\t"
      "rjmp 11f\n"
      "9:\n\t"  // none free: the run is counted, in no region
      "subi r30, lo8(-(%[dropped]))\n\t"
      "sbci r31, hi8(-(%[dropped]))\n\t"
      "ld %[t], Z\n\t"
      "cpi %[t], 0xFF\n\t"
      "breq 31f\n\t"
      "inc %[t]\n\t"
      "st Z, %[t]\n"
      "31:\n\t"
      "rjmp 11f\n"
      "8:\n\t"
      "mul %[region], %[fifteen]\n\t"
      "movw r30, r0\n\t"
      "add r30, %A[regions]\n\t"
      "adc r31, %B[regions]\n\t"
      "clr r1\n"
      "10:\n\t"  // the run goes into region Z
      "std Y+3, %[region]\n\t"
      "ldd %[u], Z+2\n\t"
      "add %[u], %[t]\n\t"
      "std Z+2, %[u]\n\t"
      "brcc 14f\n\t"  // a high byte only when carried into (rarely)
      "ldd %[u], Z+3\n\t"
      "inc %[u]\n\t"
      "std Z+3, %[u]\n"  // pixels
      "14:\n\t"
      "ldd %[u], Z+4\n\t"
      "add %[u], %A[acc]\n\t"
      "std Z+4, %[u]\n\t"
      "ldd %[u], Z+5\n\t"
      "adc %[u], %B[acc]\n\t"
      "std Z+5, %[u]\n\t"
      "brcc 15f\n\t"
      "ldd %[u], Z+6\n\t"
      "inc %[u]\n\t"
      "std Z+6, %[u]\n"  // sum_x
      "15:\n\t"
      "mul %[t], %[y]\n\t"
      "ldd %[u], Z+7\n\t"
      "add %[u], r0\n\t"
      "std Z+7, %[u]\n\t"
      "ldd %[u], Z+8\n\t"
      "adc %[u], r1\n\t"
      "std Z+8, %[u]\n\t"
      "clr r1\n\t"  // eor: the carry stays
      "brcc 16f\n\t"
      "ldd %[u], Z+9\n\t"
      "inc %[u]\n\t"
      "std Z+9, %[u]\n"  // sum_y
      "16:\n\t"
      "ldd %[u], Z+10\n\t"
      "cp %[start], %[u]\n\t"
      "brsh 12f\n\t"
      "std Z+10, %[start]\n"
      "12:\n\t"
      "ldd %[u], Z+11\n\t"
      "cp %[u], %[last]\n\t"
      "brsh 13f\n\t"
      "std Z+11, %[last]\n"
      "13:\n\t"
      "std Z+13, %[y]\n\t"  // y_max: the lines come in order, this one is the last
      "std Z+14, %[stamp]\n"  // touched: this line's stamp
      "11:\n\t"
      "adiw r28, 4\n\t"
      "dec %[count]\n\t"
      "breq 99f\n\t"
      "rjmp 1b\n"
      // t = the root of region t (at most 20 steps, as root_of); X = its record
      "20:\n\t"
      "ldi %[u], 20\n"
      "21:\n\t"
      "mul %[t], %[fifteen]\n\t"
      "movw r26, r0\n\t"
      "add r26, %A[regions]\n\t"
      "adc r27, %B[regions]\n\t"
      "ld %B[acc], X\n\t"
      "cp %B[acc], %[t]\n\t"
      "breq 22f\n\t"
      "mov %[t], %B[acc]\n\t"
      "dec %[u]\n\t"
      "brne 21b\n"
      "22:\n\t"
      "clr r1\n\t"
      "ret\n"
      "99:\n\t"
      "pop r29\n\t"
      "pop r28"
      : [count] "+r"(count), [first] "+r"(first_above), [merged] "+r"(merged), [start] "=&r"(start),
        [last] "=&r"(last), [object] "=&r"(object), [region] "=&d"(region), [t] "=&d"(t), [u] "=&d"(u),
        [acc] "=&r"(acc), [chain] "+x"(chain)
      : [above_end] "r"(above_end), [regions] "r"(regions), [y] "r"(y), [stamp] "r"(stamp), [fifteen] "r"(fifteen),
        [free_head] "i"(offsetof(RegionState, free_head) - offsetof(RegionState, regions)),
        [dropped] "i"(offsetof(RegionState, dropped_regions) - offsetof(RegionState, free_head))
      : "r30", "r31", "memory");
  return merged != 0;
}
#else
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
void add_run(Region& region, uint8_t start, uint8_t length, uint8_t y, uint8_t stamp) {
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
  r->flags = stamp;
}

__attribute__((noinline, optimize("O2"))) bool connect_runs(RegionState& s, Run* runs, uint8_t count, const Run* above,
                                                  uint8_t above_count) {
  bool merged = false;
  const Run* const above_end = above + above_count;
  const Run* first_above = above;
  Region* const regions = in_register(s.regions);
  const uint8_t y = s.line;
  const uint8_t stamp = region_stamp(y);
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
    add_run(regions[region], start, length, y, stamp);
  }
  return merged;
}

#endif

// After the line: every merged region goes into its root and is freed
// (physical merge; only after a logical merge: otherwise every region in
// use is a root and every run points at one); a root no run of this line
// touched is finished. The regions in use before the line are those of
// the line before's runs (the untouched ones were finished then), so only
// they can finish now: they are visited through those runs (in their
// order, x), not by a pass over all 20 regions every line (some 400
// cycles); a touched region carries this line's stamp (region_stamp).
#if defined(__AVR__)
// close_line's walk on the AVR: the region of the next run from `at` (a
// run's region field; `left` runs to go) that is in use and carries no
// stamp of this line, both moved past it; kNoRegion when none is left.
inline uint8_t next_finished(const uint8_t*& at, uint8_t& left, const Region* regions, uint8_t stamp) {
  static_assert(offsetof(Run, region) == 3 && offsetof(Region, flags) == 14, "next_finished's offsets");
  const uint8_t* p = at;
  uint8_t n = left, i, f, fifteen;
  asm volatile(
      "ldi %[fifteen], 15\n\t"
      "tst %[n]\n\t"
      "breq 3f\n"
      "1:\n\t"
      "ld %[i], X\n\t"
      "adiw r26, 4\n\t"
      "cpi %[i], 0xFF\n\t"
      "breq 2f\n\t"  // a run in no region
      "mul %[i], %[fifteen]\n\t"
      "movw r30, r0\n\t"
      "clr r1\n\t"
      "add r30, %A[regions]\n\t"
      "adc r31, %B[regions]\n\t"
      "ldd %[f], Z+14\n\t"
      "cp %[f], %[stamp]\n\t"
      "breq 2f\n\t"  // a run of this line went into it
      "sbrc %[f], 0\n\t"
      "rjmp 4f\n"  // in use (a region merged away this line is free already)
      "2:\n\t"
      "dec %[n]\n\t"
      "brne 1b\n"
      "3:\n\t"
      "ldi %[i], 0xFF\n\t"
      "rjmp 5f\n"
      "4:\n\t"
      "dec %[n]\n"
      "5:"
      : "+x"(p), [n] "+r"(n), [i] "=&d"(i), [f] "=&r"(f), [fifteen] "=&d"(fifteen)
      : [regions] "r"(regions), [stamp] "r"(stamp)
      : "r30", "r31", "memory");  // reads the regions free_region() just wrote
  at = p;
  left = n;
  return i;
}
#endif

// The physical merge, out of the frame loop (a line in ten merges: its
// code there cost the other lines registers).
__attribute__((noinline)) void physical_merge(RegionState& s, Run* runs, uint8_t count) {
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

inline void close_line(RegionState& s, Run* runs, uint8_t count, const Run* above,
                                          uint8_t above_count, bool merged) {
  if (merged) physical_merge(s, runs, count);
  const uint8_t stamp = region_stamp(s.line);
#if defined(__AVR__)
  const uint8_t* at = &above->region;
  uint8_t left = above_count;
  for (;;) {
    const uint8_t i = next_finished(at, left, s.regions, stamp);
    if (i == kNoRegion) break;
    report(s, s.regions[i]);
    free_region(s, i);
  }
#else
  for (const Run* k = above; k != above + above_count; ++k) {
    const uint8_t i = k->region;
    if (i == kNoRegion) continue;
    Region* r = in_register(&s.regions[i]);
    // In use and untouched; a region merged away this line is free already.
    const uint8_t flags = r->flags;
    if (!(flags & kInUse) || flags == stamp) continue;
    report(s, *r);
    free_region(s, i);
  }
#endif
}

}  // namespace

// No memset of the 615 B (3,000 cycles on the AVR): what a frame reads is
// set here or before it is read - a run when its line is encoded, every
// field of a region when it is taken from the FILO, a result when kept.
void regions_begin_frame(RegionState& s, const RegionSettings& settings) {
  s.run_count[0] = 0;
  s.run_count[1] = 0;
  s.previous = 0;
  s.line = 0;
  // FILO: index 0 comes out first.
  for (uint8_t i = 0; i < kMaxRegions; ++i) {
    s.regions[i].father = static_cast<uint8_t>(i + 1 < kMaxRegions ? i + 1 : kNoRegion);
    s.regions[i].flags = 0;
  }
  s.free_head = 0;
  s.free_count = kMaxRegions;
  s.result_count = 0;
  s.dropped_runs = 0;
  s.dropped_regions = 0;
  s.min_pixels = settings.min_pixels > 1 ? settings.min_pixels : 1;  // 0 and 1 keep every region
}

void regions_add_line(RegionState& s, const uint8_t* classes) {
  if (s.line >= kImageHeight) return;
  regions_add_frame_line(s, classes);
}

void regions_add_frame_line(RegionState& s, const uint8_t* classes) {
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

// A pointer, its value hidden from the optimiser (region growing's and the
// edges' state). With LTO avr-gcc knows the state's static address and
// reaches each field of an array element as that address plus i x the
// element's size, recomputed at every access (region growing's add_run's
// updates took some 180 cycles a run); a pointer it cannot fold stays in Y
// or Z and each field is one ldd/std with a displacement.
#pragma once

namespace vision_fw {

template <typename T>
inline T* in_register(T* p) {
#if defined(__AVR__)
  asm("" : "+b"(p));
#endif
  return p;
}

}  // namespace vision_fw

// Fixed-point products the chip's multiplier does faster than C: the
// backend's multiply_port.hpp supplies them inline; this header states the
// contract.
#pragma once
#include <stdint.h>
#include "multiply_port.hpp"

namespace mcu {

// The signed product a b in 2^-16 steps, rounded half up: floor(a b / 2^16
// + 1/2), modulo 2^32 (a Q15.16 product, cm5_os/walk/fix16.hpp). The same
// bits on every backend: the AVR's from 15 byte products of its MUL (82
// cycles inline, where avr-gcc 5.4's int64 product and shift is some 350),
// the host's from an int64.
using port::multiply_q16;

}  // namespace mcu

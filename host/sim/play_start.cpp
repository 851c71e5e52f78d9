#include "play_start.hpp"

#include <cmath>
#include <random>

namespace host {

namespace {
// Uniform in [low, high) from the generator's bits, the same on every
// standard library (std::uniform_real_distribution is not).
double uniform(std::mt19937_64& rng, double low, double high) {
  return low + (high - low) * static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}
}  // namespace

PlayStart play_start(uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 12345u);
  PlayStart s{};
  s.robot[0] = uniform(rng, -2.0, -1.0);
  s.robot[1] = uniform(rng, -1.0, 1.0);
  s.robot[2] = uniform(rng, -90.0, 90.0);
  do {
    s.ball[0] = uniform(rng, -0.3, 0.8);
    s.ball[1] = uniform(rng, -1.0, 1.0);
  } while (std::hypot(s.ball[0] - s.robot[0], s.ball[1] - s.robot[1]) < 0.7);
  return s;
}

}  // namespace host

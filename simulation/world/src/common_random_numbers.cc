#include "foa/simulation/common_random_numbers.h"

#include <cmath>

#include "foa/geometry.h"

namespace foa::simulation {
namespace {

// The 64-bit key of (seed, step, sensor, target, channel, draw): each index
// goes through the mixer before the next is added, so nearby keys differ in
// every bit.
std::uint64_t Key(std::uint64_t seed, long long step, int sensor, int target, int channel,
                  int draw) {
  std::uint64_t key = MixBits(seed);
  for (std::uint64_t part :
       {static_cast<std::uint64_t>(step), static_cast<std::uint64_t>(sensor),
        static_cast<std::uint64_t>(target), static_cast<std::uint64_t>(channel),
        static_cast<std::uint64_t>(draw)}) {
    key = MixBits(key ^ part);
  }
  return key;
}

// The top 53 bits as a double in (0, 1): never 0, so log() below is finite.
double ToOpenUnit(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1p-53; }

}  // namespace

std::uint64_t MixBits(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

double CommonRandomNumbers::Uniform(long long step, int sensor, int target, int channel) const {
  return ToOpenUnit(Key(seed_, step, sensor, target, channel, 0));
}

double CommonRandomNumbers::Normal(long long step, int sensor, int target, int channel) const {
  // Box-Muller: sqrt(-2 ln u1) cos(2 pi u2) is N(0, 1) for independent
  // uniforms u1, u2 in (0, 1).
  const double u1 = ToOpenUnit(Key(seed_, step, sensor, target, channel, 0));
  const double u2 = ToOpenUnit(Key(seed_, step, sensor, target, channel, 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace foa::simulation

#include "random.h"

#include <cmath>

#include "foa/geometry.h"

namespace foa::filters::internal {

MersenneTwister64::MersenneTwister64(result_type seed) {
  // The standard's initialisation: x_i = f (x_(i-1) xor (x_(i-1) >> 62)) + i.
  state_[0] = seed;
  for (int i = 1; i < kStateSize; ++i) {
    const result_type previous = state_[i - 1];
    state_[i] = 6364136223846793005ULL * (previous ^ (previous >> 62)) + i;
  }
}

void MersenneTwister64::Refresh() {
  // x_k <- x_(k+m) xor twist(upper 33 bits of x_k | lower 31 bits of x_(k+1)),
  // indices mod n; twist(y) = (y >> 1) xor (a if y is odd), the odd case as a
  // mask rather than a branch.
  constexpr result_type kUpper = ~result_type{0} << 31;
  constexpr result_type kLower = ~kUpper;
  constexpr result_type kTwist = 0xb5026f5aa96619e9ULL;
  auto twist = [](result_type y) { return (y >> 1) ^ ((~(y & 1) + 1) & kTwist); };
  int k = 0;
  for (; k < kStateSize - kShift; ++k) {
    state_[k] = state_[k + kShift] ^ twist((state_[k] & kUpper) | (state_[k + 1] & kLower));
  }
  for (; k < kStateSize - 1; ++k) {
    state_[k] =
        state_[k + kShift - kStateSize] ^ twist((state_[k] & kUpper) | (state_[k + 1] & kLower));
  }
  state_[k] = state_[kShift - 1] ^ twist((state_[k] & kUpper) | (state_[0] & kLower));
  next_ = 0;
}

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + (stream + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

const NormalSampler::Tables& NormalSampler::tables() {
  static const Tables instance = [] {
    // The layers split the area under f(x) = exp(-x^2 / 2), x >= 0, into
    // kLayers pieces of equal area v: the base strip [0, r] x [0, f(r)] plus
    // the tail beyond r, then rectangles stacked up to f(0) = 1. r is the
    // value for which the top layer closes exactly at x = 0 (Marsaglia and
    // Tsang's constant for 256 layers).
    constexpr double r = 3.6541528853610088;
    const double f_r = std::exp(-0.5 * r * r);
    const double v = r * f_r + std::sqrt(0.5 * kPi) * std::erfc(r / std::sqrt(2.0));
    Tables t;
    t.x[0] = v / f_r;
    t.x[1] = r;
    for (int i = 1; i < kLayers - 1; ++i) {
      t.x[i + 1] = std::sqrt(-2.0 * std::log(std::exp(-0.5 * t.x[i] * t.x[i]) + v / t.x[i]));
    }
    t.x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) t.f[i] = std::exp(-0.5 * t.x[i] * t.x[i]);
    for (int i = 0; i < kLayers; ++i) t.ratio[i] = t.x[i + 1] / t.x[i];
    return t;
  }();
  return instance;
}

}  // namespace foa::filters::internal

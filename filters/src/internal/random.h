// The random draws the filters make. The generator is the 64-bit Mersenne
// Twister, fully specified by the C++ standard ([rand.eng.mers]); the
// distributions are computed here rather than by the implementation-defined
// std:: ones, so a seed gives the same particles on every platform.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

namespace foa::filters::internal {

// std::mt19937_64, bit for bit (a test compares the two), with a branch-free
// state refresh. libstdc++'s refresh branches on the low bit of every state
// word — a coin flip the processor mispredicts half the time, which makes
// each 64-bit draw cost several nanoseconds; here that bit selects the
// twist constant through a mask.
class MersenneTwister64 {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  explicit MersenneTwister64(result_type seed = 5489u);
  result_type operator()() {
    if (next_ == kStateSize) Refresh();
    return Temper(state_[next_++]);
  }

  // For vectorised consumers (particle_kernels.cc): the state words of the
  // next draws, at least one (the state is refreshed when none is left),
  // each giving the draw Temper(word); Discard(n) then consumes n of them.
  std::span<const result_type> Pending() {
    if (next_ == kStateSize) Refresh();
    return std::span<const result_type>(state_).subspan(next_);
  }
  void Discard(int n) { next_ += n; }
  static constexpr result_type kTemperMask1 = 0x5555555555555555ULL;
  static constexpr result_type kTemperMask2 = 0x71d67fffeda60000ULL;
  static constexpr result_type kTemperMask3 = 0xfff7eee000000000ULL;
  static result_type Temper(result_type z) {
    z ^= (z >> 29) & kTemperMask1;
    z ^= (z << 17) & kTemperMask2;
    z ^= (z << 37) & kTemperMask3;
    return z ^ (z >> 43);
  }

 private:
  static constexpr int kStateSize = 312;  // n
  static constexpr int kShift = 156;      // m
  void Refresh();

  std::array<result_type, kStateSize> state_;
  int next_ = kStateSize;
};

// Uniform in [0, 1), 53 random bits.
template <typename Engine>
double UnitUniform(Engine& rng) {
  return static_cast<double>(rng() >> 11) * 0x1p-53;
}

// A well-mixed seed for stream `stream` of a filter seeded with `seed`: the
// SplitMix64 finaliser of seed + (stream + 1) * golden ratio, so nearby
// seeds and streams give unrelated generator states.
std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream);

// Standard normal draws by the ziggurat method (Marsaglia and Tsang, "The
// ziggurat method for generating random variables", J. Stat. Software 5(8),
// 2000), with 256 layers. Each 64-bit draw of the generator serves two
// attempts, one per 32-bit half: 8 bits pick the layer and the other 24 a
// uniform u in [-1, 1); about 99% of attempts end there with u x[layer], so
// a normal costs about half a generator draw and a multiply. The fast path's
// values lie on a grid of 2^-23 of their layer's width (at most 4.4e-7); the
// wedges and the tail use 53-bit uniforms.
//
//   NormalSampler normal;             // one per stream and loop: it holds a
//   double z = normal(rng);           // half-used draw between calls
class NormalSampler {
 public:
  NormalSampler() : t_(tables()) {}
  // The fast path, small enough to inline into a loop.
  template <typename Engine>
  double operator()(Engine& rng) {
    int layer;
    double u;
    Attempt(rng, &layer, &u);
    if (u < t_.ratio[layer] && u > -t_.ratio[layer]) return u * t_.x[layer];
    return Retry(rng, layer, u);
  }

  // For vectorised samplers (particle_kernels.cc), which run the fast path
  // on whole generator draws and call operator() for the rest: whether half
  // a draw is pending, and the fast path's tables (layer i's edge x[i] and
  // the ratio x[i+1] / x[i], i < 256).
  bool has_spare() const { return has_spare_; }
  static const double* layer_edges() { return tables().x.data(); }
  static const double* layer_ratios() { return tables().ratio.data(); }

 private:
  static constexpr int kLayers = 256;
  struct Tables {
    // x[i]: right edge of layer i's rectangle (x[0] the base strip's virtual
    // width, x[kLayers] = 0); f[i] = exp(-x[i]^2 / 2); ratio[i] = x[i+1] / x[i].
    std::array<double, kLayers + 1> x;
    std::array<double, kLayers + 1> f;
    std::array<double, kLayers> ratio;
  };
  static const Tables& tables();

  // One attempt's layer and u in [-1, 1), from half a generator draw: the
  // low 8 bits pick the layer, the top 24, as a signed integer, give u.
  template <typename Engine>
  void Attempt(Engine& rng, int* layer, double* u) {
    std::uint32_t half;
    if (has_spare_) {
      half = static_cast<std::uint32_t>(spare_);
    } else {
      const std::uint64_t bits = rng();
      half = static_cast<std::uint32_t>(bits);
      spare_ = bits >> 32;
    }
    has_spare_ = !has_spare_;
    *layer = static_cast<int>(half & 0xff);
    *u = static_cast<double>(static_cast<std::int32_t>(half) >> 8) * 0x1p-23;
  }
  // The slow path: the attempt (layer, u) left its layer's inner rectangle;
  // try its wedge or the tail, then fresh attempts until one is accepted.
  template <typename Engine>
  double Retry(Engine& rng, int layer, double u);
  // Layer 0 outside the base rectangle: a tail draw. Another layer outside
  // its inner rectangle: x when it passes the wedge test, else nullopt.
  template <typename Engine>
  std::optional<double> DrawSlow(Engine& rng, int layer, double x) const;

  const Tables& t_;
  std::uint64_t spare_ = 0;  // the unused upper half of the last draw
  bool has_spare_ = false;
};

template <typename Engine>
double NormalSampler::Retry(Engine& rng, int layer, double u) {
  for (;;) {
    if (const std::optional<double> x = DrawSlow(rng, layer, u * t_.x[layer])) return *x;
    Attempt(rng, &layer, &u);
    if (u < t_.ratio[layer] && u > -t_.ratio[layer]) return u * t_.x[layer];
  }
}

template <typename Engine>
std::optional<double> NormalSampler::DrawSlow(Engine& rng, int layer, double x) const {
  if (layer == 0) {
    // The tail |x| > r (Marsaglia 1964): a = -ln(U1) / r, b = -ln(U2),
    // accepted when 2 b > a^2; then r + a is a tail draw.
    const double r = t_.x[1];
    for (;;) {
      const double a = -std::log(1.0 - UnitUniform(rng)) / r;
      const double b = -std::log(1.0 - UnitUniform(rng));
      if (2.0 * b > a * a) return x < 0 ? -(r + a) : r + a;
    }
  }
  // The wedge between the layer's inner and outer edges: a uniform height
  // in the layer, accepted when it falls under the curve.
  const double height = t_.f[layer] + UnitUniform(rng) * (t_.f[layer + 1] - t_.f[layer]);
  if (height < std::exp(-0.5 * x * x)) return x;
  return std::nullopt;
}

}  // namespace foa::filters::internal

// The particle filter's SIMD kernels (particle_kernels.h). Highway compiles
// this file once per instruction-set level: foreach_target.h includes it
// again with HWY_TARGET set to each, and the HWY_ONCE part at the end holds
// the dispatching functions.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "internal/particle_kernels.cc"
#include "internal/particle_kernels.h"

#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>

#include "foa/geometry.h"
#include "internal/random.h"

HWY_BEFORE_NAMESPACE();
namespace foa::filters::internal {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Full vectors of doubles, and one lane for the tails: the same code, so the
// same bits, for both.
using D = hn::ScalableTag<double>;
using D1 = hn::CappedTag<double, 1>;
constexpr double kImpossible = -std::numeric_limits<double>::infinity();

// Sums are taken in kPartialSums interleaved partial sums, element i in sum
// i % kPartialSums, then added in index order: a vector of N lanes holds
// N of them, so every level adds the same numbers in the same order.
constexpr int kPartialSums = 8;
static_assert(kPartialSums % hn::MaxLanes(D()) == 0);

// |atan2(u x d, u . d)|, the angle in [0, pi] between u and d; 0 for d = 0.
//
// Octant reduction to t = min / max of |u x d| and |u . d| in [0, 1], then
// atan t = pi/4 + atan((t - 1) / (t + 1)) for t > tan(pi/8), so the
// polynomial only sees |s| <= tan(pi/8) = 0.414. There atan s = s P(s^2)
// with P the degree-6 minimax fit of atan(s) / s (Lawson's iteratively
// reweighted least squares on Chebyshev nodes, long double), maximum error
// 4.0e-12. Every arm of every select is computed: no branch per lane.
template <class DV, class V = hn::Vec<DV>>
HWY_INLINE V AngleBetween(DV d, V ux, V uy, V dx, V dy) {
  const V cross = hn::Abs(hn::Sub(hn::Mul(ux, dy), hn::Mul(uy, dx)));
  const V dot = hn::Add(hn::Mul(ux, dx), hn::Mul(uy, dy));
  const V along = hn::Abs(dot);
  const auto cross_smaller = hn::Lt(cross, along);
  const V low = hn::IfThenElse(cross_smaller, cross, along);
  const V high = hn::IfThenElse(cross_smaller, along, cross);
  const auto reduce = hn::Gt(low, hn::Mul(hn::Set(d, 0.41421356237309504880), high));
  const V numerator = hn::IfThenElse(reduce, hn::Sub(low, high), low);
  const V denominator = hn::IfThenElse(reduce, hn::Add(low, high), high);
  // high = 0 only for d = 0, where numerator = 0 too: the angle is 0.
  const V s = hn::Div(
      numerator, hn::IfThenElse(hn::Gt(denominator, hn::Zero(d)), denominator, hn::Set(d, 1.0)));
  const V s2 = hn::Mul(s, s);
  V p = hn::Set(d, 4.55673776627581810e-02);
  p = hn::Add(hn::Set(d, -8.37197718948914922e-02), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, 1.10223673504237204e-01), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, -1.42797155751893876e-01), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, 1.99997896338571128e-01), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, -3.33333300633353269e-01), hn::Mul(s2, p));
  p = hn::Add(hn::Set(d, 9.99999999852622098e-01), hn::Mul(s2, p));
  const V atan_s = hn::Mul(s, p);
  const V reduced = hn::Add(hn::Set(d, 0.25 * kPi), atan_s);
  const V octant = hn::IfThenElse(reduce, reduced, atan_s);  // atan(low / high), [0, pi/4]
  const V complement = hn::Sub(hn::Set(d, 0.5 * kPi), octant);
  const V quadrant = hn::IfThenElse(hn::Gt(cross, along), complement, octant);
  const V supplement = hn::Sub(hn::Set(d, kPi), quadrant);
  return hn::IfThenElse(hn::Lt(dot, hn::Zero(d)), supplement, quadrant);
}

// exp(x) for x <= 0, Cephes' exp: x = n ln 2 + r with |r| <= ln(2) / 2 (ln 2
// in two parts, so n ln 2 is exact), exp(r) = 1 + 2 r P(r^2) / (Q(r^2) -
// r P(r^2)), times 2^n from the exponent bits. 0 below -708, where 2^n
// would be subnormal, and for -inf.
template <class DV, class V = hn::Vec<DV>>
HWY_INLINE V ExpOfNonPositive(DV d, V x) {
  constexpr double kFloor = -708.0;
  const hn::RebindToSigned<DV> di;
  const V clamped = hn::Max(x, hn::Set(d, kFloor));
  const V n =
      hn::Floor(hn::Add(hn::Mul(clamped, hn::Set(d, 1.4426950408889634074)), hn::Set(d, 0.5)));
  const V r = hn::Sub(hn::Sub(clamped, hn::Mul(n, hn::Set(d, 6.93145751953125e-1))),
                      hn::Mul(n, hn::Set(d, 1.42860682030941723212e-6)));
  const V r2 = hn::Mul(r, r);
  V p = hn::Set(d, 1.26177193074810590878e-4);
  p = hn::Add(hn::Mul(p, r2), hn::Set(d, 3.02994407707441961300e-2));
  p = hn::Add(hn::Mul(p, r2), hn::Set(d, 9.99999999999999999910e-1));
  const V rp = hn::Mul(r, p);
  V q = hn::Set(d, 3.00198505138664455042e-6);
  q = hn::Add(hn::Mul(q, r2), hn::Set(d, 2.52448340349684104192e-3));
  q = hn::Add(hn::Mul(q, r2), hn::Set(d, 2.27265548208155028766e-1));
  q = hn::Add(hn::Mul(q, r2), hn::Set(d, 2.00000000000000000009e0));
  const V e = hn::Add(hn::Set(d, 1.0), hn::Mul(hn::Set(d, 2.0), hn::Div(rp, hn::Sub(q, rp))));
  const auto biased = hn::Add(hn::ConvertTo(di, n), hn::Set(di, 1023));
  const V two_to_n = hn::BitCast(d, hn::ShiftLeft<52>(biased));
  return hn::IfThenElseZero(hn::Ge(x, hn::Set(d, kFloor)), hn::Mul(e, two_to_n));
}

// The sum of one term's log-likelihood for the particles (x, y), -inf
// beyond its gate.
template <class DV, class V = hn::Vec<DV>>
HWY_INLINE V LogLikelihood(DV d, const LikelihoodTerm& term, V x, V y) {
  const V impossible = hn::Set(d, kImpossible);
  switch (term.kind) {
    case MeasurementKind::kBearing: {
      // The residual is the angle between the measured direction and the
      // direction to the particle: wrapped by construction.
      const V angle =
          AngleBetween(d, hn::Set(d, term.ux), hn::Set(d, term.uy), hn::Sub(x, hn::Set(d, term.px)),
                       hn::Sub(y, hn::Set(d, term.py)));
      const V log_likelihood = hn::Mul(hn::Mul(hn::Set(d, term.scale), angle), angle);
      return hn::IfThenElse(hn::Gt(angle, hn::Set(d, term.gate)), impossible, log_likelihood);
    }
    case MeasurementKind::kRange: {
      const V dx = hn::Sub(x, hn::Set(d, term.px));
      const V dy = hn::Sub(y, hn::Set(d, term.py));
      const V residual =
          hn::Sub(hn::Set(d, term.range), hn::Sqrt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy))));
      const V log_likelihood = hn::Mul(hn::Mul(hn::Set(d, term.scale), residual), residual);
      return hn::IfThenElse(hn::Gt(hn::Abs(residual), hn::Set(d, term.gate)), impossible,
                            log_likelihood);
    }
    case MeasurementKind::kPositionFix: {
      // -r^T R^-1 r / 2; the gate is on the Mahalanobis distance.
      const V rx = hn::Sub(hn::Set(d, term.px), x);
      const V ry = hn::Sub(hn::Set(d, term.py), y);
      const V xx = hn::Mul(hn::Mul(hn::Set(d, term.info_xx), rx), rx);
      const V xy = hn::Mul(hn::Mul(hn::Set(d, 2.0 * term.info_xy), rx), ry);
      const V yy = hn::Mul(hn::Mul(hn::Set(d, term.info_yy), ry), ry);
      const V mahalanobis_squared = hn::Add(hn::Add(xx, xy), yy);
      return hn::IfThenElse(hn::Gt(mahalanobis_squared, hn::Set(d, term.gate)), impossible,
                            hn::Mul(hn::Set(d, -0.5), mahalanobis_squared));
    }
  }
  return impossible;
}

// Running maximum and the kPartialSums partial sums of w and w^2.
struct Accumulators {
  double max = kImpossible;
  std::array<double, kPartialSums> sum{};
  std::array<double, kPartialSums> sum_of_squares{};

  BlockSums Total() const {
    BlockSums total{max, 0.0, 0.0};
    for (int k = 0; k < kPartialSums; ++k) {
      total.sum += sum[k];
      total.sum_of_squares += sum_of_squares[k];
    }
    return total;
  }
};

// Runs value(d, i) -> (log-weight, weight) vectors over i in [0, count),
// storing both and accumulating their maximum and sums: full vectors over
// whole groups of kPartialSums elements, then one lane at a time.
template <typename Value>
BlockSums Accumulate(int count, double* log_weights_out, double* weights_out, const Value& value) {
  const D d;
  constexpr int kLanes = static_cast<int>(hn::MaxLanes(d));
  constexpr int kVectors = kPartialSums / kLanes;
  Accumulators accumulators;
  int i = 0;
  if (count >= kPartialSums) {
    hn::Vec<D> max = hn::Set(d, kImpossible);
    std::array<hn::Vec<D>, kVectors> sum;
    std::array<hn::Vec<D>, kVectors> sum_of_squares;
    for (int v = 0; v < kVectors; ++v) sum[v] = sum_of_squares[v] = hn::Zero(d);
    for (; i + kPartialSums <= count; i += kPartialSums) {
      for (int v = 0; v < kVectors; ++v) {
        const auto [log_weight, weight] = value(d, i + v * kLanes);
        if (log_weights_out != nullptr) hn::StoreU(log_weight, d, log_weights_out + i + v * kLanes);
        hn::StoreU(weight, d, weights_out + i + v * kLanes);
        max = hn::Max(max, log_weight);
        sum[v] = hn::Add(sum[v], weight);
        sum_of_squares[v] = hn::Add(sum_of_squares[v], hn::Mul(weight, weight));
      }
    }
    accumulators.max = hn::GetLane(hn::MaxOfLanes(d, max));
    for (int v = 0; v < kVectors; ++v) {
      hn::StoreU(sum[v], d, accumulators.sum.data() + v * kLanes);
      hn::StoreU(sum_of_squares[v], d, accumulators.sum_of_squares.data() + v * kLanes);
    }
  }
  const D1 d1;
  for (int k = 0; i < count; ++i, ++k) {
    const auto [log_weight, weight] = value(d1, i);
    const double l = hn::GetLane(log_weight);
    const double w = hn::GetLane(weight);
    if (log_weights_out != nullptr) log_weights_out[i] = l;
    weights_out[i] = w;
    accumulators.max = std::max(accumulators.max, l);
    accumulators.sum[k] += w;
    accumulators.sum_of_squares[k] += w * w;
  }
  return accumulators.Total();
}

BlockSums WeighBlock(std::span<const LikelihoodTerm> terms, const double* x, const double* y,
                     const double* prior, int count, double* posterior, double* weights) {
  return Accumulate(count, posterior, weights, [&](auto d, int i) {
    const auto px = hn::LoadU(d, x + i);
    const auto py = hn::LoadU(d, y + i);
    auto l = prior != nullptr ? hn::LoadU(d, prior + i) : hn::Zero(d);
    for (const LikelihoodTerm& term : terms) l = hn::Add(l, LogLikelihood(d, term, px, py));
    // A NaN log-weight becomes -inf: that particle is impossible.
    const auto impossible = hn::Set(d, kImpossible);
    l = hn::IfThenElse(hn::Gt(l, impossible), l, impossible);
    return std::pair{l, ExpOfNonPositive(d, l)};
  });
}

BlockSums ExponentiateBlock(const double* log_weights, double offset, int count, double* weights) {
  return Accumulate(count, nullptr, weights, [&](auto d, int i) {
    const auto l = hn::LoadU(d, log_weights + i);
    return std::pair{l, ExpOfNonPositive(d, hn::Sub(l, hn::Set(d, offset)))};
  });
}

template <class DV>
HWY_INLINE void LinearCombinationAt(DV d, double offset, std::span<const double> coefficients,
                                    const double* const* sources, int i, double* out) {
  auto value = hn::Set(d, offset);
  for (std::size_t k = 0; k < coefficients.size(); ++k) {
    value = hn::Add(value, hn::Mul(hn::Set(d, coefficients[k]), hn::LoadU(d, sources[k] + i)));
  }
  hn::StoreU(value, d, out + i);
}

void LinearCombination(double offset, std::span<const double> coefficients,
                       const double* const* sources, int count, double* out) {
  const D d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  int i = 0;
  for (; i + lanes <= count; i += lanes)
    LinearCombinationAt(d, offset, coefficients, sources, i, out);
  for (; i < count; ++i) LinearCombinationAt(D1(), offset, coefficients, sources, i, out);
}

void FillNormals(MersenneTwister64& rng, NormalSampler& normal, double* out, int count) {
  // The ziggurat's fast path (random.h) on whole generator draws: lane j
  // of a vector of N draws gives the attempts 2j (its low half) and 2j + 1
  // (its high half). Up to the first attempt that leaves its layer's inner
  // rectangle the values are the scalar sampler's; that attempt and the
  // rest of its draw go to the scalar sampler, with the generator where it
  // would be.
  const D d;
  const hn::RebindToSigned<D> di;
  const hn::RebindToUnsigned<D> du;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const double* edges = NormalSampler::layer_edges();
  const double* ratios = NormalSampler::layer_ratios();
  const auto layer_bits = hn::Set(du, 0xff);
  const auto unit = hn::Set(d, 0x1p-23);
  int i = 0;
  while (i < count) {
    if (!normal.has_spare() && count - i >= 2 * lanes) {
      const std::span<const std::uint64_t> pending = rng.Pending();
      if (static_cast<int>(pending.size()) >= lanes) {
        auto z = hn::LoadU(du, pending.data());
        z = hn::Xor(z,
                    hn::And(hn::ShiftRight<29>(z), hn::Set(du, MersenneTwister64::kTemperMask1)));
        z = hn::Xor(z, hn::And(hn::ShiftLeft<17>(z), hn::Set(du, MersenneTwister64::kTemperMask2)));
        z = hn::Xor(z, hn::And(hn::ShiftLeft<37>(z), hn::Set(du, MersenneTwister64::kTemperMask3)));
        z = hn::Xor(z, hn::ShiftRight<43>(z));
        // Each half: the low 8 bits pick the layer, the top 24 (signed)
        // give u in [-1, 1).
        const auto low_layer = hn::BitCast(di, hn::And(z, layer_bits));
        const auto high_layer = hn::BitCast(di, hn::And(hn::ShiftRight<32>(z), layer_bits));
        const auto signed_z = hn::BitCast(di, z);
        const auto low_u =
            hn::Mul(hn::ConvertTo(d, hn::ShiftRight<40>(hn::ShiftLeft<32>(signed_z))), unit);
        const auto high_u = hn::Mul(hn::ConvertTo(d, hn::ShiftRight<40>(signed_z)), unit);
        const auto low_ratio = hn::GatherIndex(d, ratios, low_layer);
        const auto high_ratio = hn::GatherIndex(d, ratios, high_layer);
        const auto low_in = hn::And(hn::Lt(low_u, low_ratio), hn::Gt(low_u, hn::Neg(low_ratio)));
        const auto high_in =
            hn::And(hn::Lt(high_u, high_ratio), hn::Gt(high_u, hn::Neg(high_ratio)));
        hn::StoreInterleaved2(hn::Mul(low_u, hn::GatherIndex(d, edges, low_layer)),
                              hn::Mul(high_u, hn::GatherIndex(d, edges, high_layer)), d, out + i);
        // Whole draws before the first attempt that left its rectangle.
        const intptr_t low_out = hn::FindFirstTrue(d, hn::Not(low_in));
        const intptr_t high_out = hn::FindFirstTrue(d, hn::Not(high_in));
        const int first_out =
            std::min(low_out < 0 ? 2 * lanes : 2 * static_cast<int>(low_out),
                     high_out < 0 ? 2 * lanes : 2 * static_cast<int>(high_out) + 1);
        const int draws = first_out / 2;
        rng.Discard(draws);
        i += 2 * draws;
        if (draws == lanes) continue;
      }
    }
    out[i++] = normal(rng);
  }
}

// sum_i term(d, i) over i in [0, count), element i in partial sum i %
// kPartialSums, then the partial sums in index order.
template <typename Term>
double PartialSum(int count, const Term& term) {
  const D d;
  constexpr int kLanes = static_cast<int>(hn::MaxLanes(d));
  constexpr int kVectors = kPartialSums / kLanes;
  std::array<double, kPartialSums> partial{};
  int i = 0;
  if (count >= kPartialSums) {
    std::array<hn::Vec<D>, kVectors> sum;
    sum.fill(hn::Zero(d));
    for (; i + kPartialSums <= count; i += kPartialSums) {
      for (int v = 0; v < kVectors; ++v) sum[v] = hn::Add(sum[v], term(d, i + v * kLanes));
    }
    for (int v = 0; v < kVectors; ++v) hn::StoreU(sum[v], d, partial.data() + v * kLanes);
  }
  for (int k = 0; i < count; ++i, ++k) partial[k] += hn::GetLane(term(D1(), i));
  double total = 0.0;
  for (double value : partial) total += value;
  return total;
}

double WeightedSum(const double* w, const double* a, int count) {
  return PartialSum(
      count, [&](auto d, int i) { return hn::Mul(hn::LoadU(d, w + i), hn::LoadU(d, a + i)); });
}

double WeightedCentralSum(const double* w, const double* a, double a_mean, const double* b,
                          double b_mean, int count) {
  return PartialSum(count, [&](auto d, int i) {
    const auto da = hn::Sub(hn::LoadU(d, a + i), hn::Set(d, a_mean));
    const auto db = hn::Sub(hn::LoadU(d, b + i), hn::Set(d, b_mean));
    return hn::Mul(hn::Mul(hn::LoadU(d, w + i), da), db);
  });
}

void AnglesBetween(double ux, double uy, const double* dx, const double* dy, int count,
                   double* out) {
  auto at = [&](auto d, int i) {
    hn::StoreU(
        AngleBetween(d, hn::Set(d, ux), hn::Set(d, uy), hn::LoadU(d, dx + i), hn::LoadU(d, dy + i)),
        d, out + i);
  };
  const D d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  int i = 0;
  for (; i + lanes <= count; i += lanes) at(d, i);
  for (; i < count; ++i) at(D1(), i);
}

}  // namespace HWY_NAMESPACE
}  // namespace foa::filters::internal
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace foa::filters::internal {

HWY_EXPORT(WeighBlock);
HWY_EXPORT(ExponentiateBlock);
HWY_EXPORT(LinearCombination);
HWY_EXPORT(FillNormals);
HWY_EXPORT(WeightedSum);
HWY_EXPORT(WeightedCentralSum);
HWY_EXPORT(AnglesBetween);

std::vector<LikelihoodTerm> LikelihoodTerms(std::span<const Measurement> measurements,
                                            double gate_sigmas) {
  std::vector<LikelihoodTerm> terms;
  terms.reserve(measurements.size());
  for (const Measurement& z : measurements) {
    LikelihoodTerm term;
    term.kind = z.kind;
    if (z.kind == MeasurementKind::kPositionFix) {
      // The closed-form inverse of the 2x2 R.
      const Mat2& R = z.fix_covariance;
      const double det = R(0, 0) * R(1, 1) - R(0, 1) * R(1, 0);
      term.px = z.fix.x();
      term.py = z.fix.y();
      term.info_xx = R(1, 1) / det;
      term.info_xy = -R(0, 1) / det;
      term.info_yy = R(0, 0) / det;
      term.gate = gate_sigmas * gate_sigmas;
    } else {
      term.px = z.sensor_position.x();
      term.py = z.sensor_position.y();
      term.ux = std::cos(z.value);
      term.uy = std::sin(z.value);
      term.range = z.value;
      term.scale = -0.5 / (z.sigma * z.sigma);
      term.gate = gate_sigmas * z.sigma;
    }
    terms.push_back(term);
  }
  return terms;
}

BlockSums WeighBlock(std::span<const LikelihoodTerm> terms, const double* x, const double* y,
                     const double* prior, int count, double* posterior, double* weights) {
  return HWY_DYNAMIC_DISPATCH(WeighBlock)(terms, x, y, prior, count, posterior, weights);
}

BlockSums ExponentiateBlock(const double* log_weights, double offset, int count, double* weights) {
  return HWY_DYNAMIC_DISPATCH(ExponentiateBlock)(log_weights, offset, count, weights);
}

void LinearCombination(double offset, std::span<const double> coefficients,
                       const double* const* sources, int count, double* out) {
  HWY_DYNAMIC_DISPATCH(LinearCombination)(offset, coefficients, sources, count, out);
}

void FillNormals(MersenneTwister64& rng, NormalSampler& normal, double* out, int count) {
  HWY_DYNAMIC_DISPATCH(FillNormals)(rng, normal, out, count);
}

double WeightedSum(const double* w, const double* a, int count) {
  return HWY_DYNAMIC_DISPATCH(WeightedSum)(w, a, count);
}

double WeightedCentralSum(const double* w, const double* a, double a_mean, const double* b,
                          double b_mean, int count) {
  return HWY_DYNAMIC_DISPATCH(WeightedCentralSum)(w, a, a_mean, b, b_mean, count);
}

void AnglesBetween(double ux, double uy, const double* dx, const double* dy, int count,
                   double* out) {
  HWY_DYNAMIC_DISPATCH(AnglesBetween)(ux, uy, dx, dy, count, out);
}

std::vector<std::int64_t> SimdTargets() {
  std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  std::sort(targets.begin(), targets.end(), std::greater<>());  // lower bits are better
  return targets;
}

const char* SimdTargetName(std::int64_t target) { return hwy::TargetName(target); }

ScopedSimdTarget::ScopedSimdTarget(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }
ScopedSimdTarget::~ScopedSimdTarget() { hwy::SetSupportedTargetsForTest(0); }

}  // namespace foa::filters::internal
#endif  // HWY_ONCE

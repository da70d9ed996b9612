// The particle-expected metric's SIMD kernel (line_of_sight_sums.h).
// Highway compiles this file once per instruction-set level: foreach_target.h
// includes it again with HWY_TARGET set to each, and the HWY_ONCE part at
// the end holds the dispatching function.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "metrics/line_of_sight_sums.cc"
#include "metrics/line_of_sight_sums.h"

#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <array>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace foa::plugins::internal {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Full vectors, and one lane for the tail: the same code, so the same bits.
using D = hn::ScalableTag<double>;
using D1 = hn::CappedTag<double, 1>;

// Element i is added to partial sum i % kPartialSums, and the partial sums
// in index order at the end: a vector of N lanes holds N of them, so every
// level adds the same numbers in the same order.
constexpr int kPartialSums = 8;
static_assert(kPartialSums % hn::MaxLanes(D()) == 0);

// The four sums' terms for the particles i .. i + lanes, zero where a
// particle has no defined measurement.
template <SensorKind kKind, class DV, class V = hn::Vec<DV>>
HWY_INLINE std::array<V, 4> Terms(DV d, V sensor_x, V sensor_y, const double* positions,
                                  const double* weights, int i) {
  V x, y;
  hn::LoadInterleaved2(d, positions + 2 * i, x, y);
  const V weight = hn::LoadU(d, weights + i);
  const V dx = hn::Sub(x, sensor_x);
  const V dy = hn::Sub(y, sensor_y);
  const V r2 = hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy));
  const V scale = hn::Div(weight, kKind == SensorKind::kRange ? r2 : hn::Mul(r2, r2));
  const V xx = hn::Mul(hn::Mul(scale, dx), dx);
  const V xy = hn::Mul(hn::Mul(scale, dx), dy);
  const V yy = hn::Mul(hn::Mul(scale, dy), dy);
  // At the sensor (r = 0), beyond double range, or so close that 1 / r^4
  // overflows: no defined measurement.
  const auto defined = hn::And(hn::And(hn::Gt(r2, hn::Zero(d)), hn::Lt(r2, hn::Inf(d))),
                               hn::IsFinite(hn::Add(xx, yy)));
  return {hn::IfThenElseZero(defined, xx), hn::IfThenElseZero(defined, xy),
          hn::IfThenElseZero(defined, yy), hn::IfThenElseZero(defined, weight)};
}

template <SensorKind kKind>
LineOfSightSums SumAll(double sensor_x, double sensor_y, const double* positions,
                       const double* weights, int count) {
  // partial[s][k]: sum s (xx, xy, yy, weight), partial sum k.
  std::array<std::array<double, kPartialSums>, 4> partial{};
  const D d;
  constexpr int kLanes = static_cast<int>(hn::MaxLanes(d));
  constexpr int kVectors = kPartialSums / kLanes;
  int i = 0;
  if (count >= kPartialSums) {
    const auto sx = hn::Set(d, sensor_x);
    const auto sy = hn::Set(d, sensor_y);
    std::array<std::array<hn::Vec<D>, kVectors>, 4> sums;
    for (auto& sum : sums) sum.fill(hn::Zero(d));
    for (; i + kPartialSums <= count; i += kPartialSums) {
      for (int v = 0; v < kVectors; ++v) {
        const auto terms = Terms<kKind>(d, sx, sy, positions, weights, i + v * kLanes);
        for (int s = 0; s < 4; ++s) sums[s][v] = hn::Add(sums[s][v], terms[s]);
      }
    }
    for (int s = 0; s < 4; ++s) {
      for (int v = 0; v < kVectors; ++v) hn::StoreU(sums[s][v], d, partial[s].data() + v * kLanes);
    }
  }
  const D1 d1;
  for (int k = 0; i < count; ++i, ++k) {
    const auto terms =
        Terms<kKind>(d1, hn::Set(d1, sensor_x), hn::Set(d1, sensor_y), positions, weights, i);
    for (int s = 0; s < 4; ++s) partial[s][k] += hn::GetLane(terms[s]);
  }
  std::array<double, 4> total{};
  for (int s = 0; s < 4; ++s) {
    for (int k = 0; k < kPartialSums; ++k) total[s] += partial[s][k];
  }
  return {total[0], total[1], total[2], total[3]};
}

LineOfSightSums SumLinesOfSight(SensorKind kind, double sensor_x, double sensor_y,
                                const double* positions, const double* weights, int count) {
  return kind == SensorKind::kRange
             ? SumAll<SensorKind::kRange>(sensor_x, sensor_y, positions, weights, count)
             : SumAll<SensorKind::kBearing>(sensor_x, sensor_y, positions, weights, count);
}

}  // namespace HWY_NAMESPACE
}  // namespace foa::plugins::internal
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace foa::plugins::internal {

HWY_EXPORT(SumLinesOfSight);

LineOfSightSums SumLinesOfSight(SensorKind kind, double sensor_x, double sensor_y,
                                const double* positions, const double* weights, int count) {
  return HWY_DYNAMIC_DISPATCH(SumLinesOfSight)(kind, sensor_x, sensor_y, positions, weights, count);
}

}  // namespace foa::plugins::internal
#endif  // HWY_ONCE

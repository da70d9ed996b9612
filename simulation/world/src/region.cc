#include "foa/simulation/region.h"

#include <cmath>

#include "foa/check.h"

namespace foa::simulation {

Region Region::Box(const Vec2& min, const Vec2& max) {
  Region region;
  region.shape = Shape::kBox;
  region.min = min;
  region.max = max;
  return region;
}

Region Region::Circle(const Vec2& center, double radius) {
  Region region;
  region.shape = Shape::kDisc;
  region.center = center;
  region.radius = radius;
  region.min = center.array() - radius;
  region.max = center.array() + radius;
  return region;
}

bool Region::Contains(const Vec2& point) const {
  if (shape == Shape::kDisc) return (point - center).squaredNorm() <= radius * radius;
  return (point.array() >= min.array()).all() && (point.array() <= max.array()).all();
}

Vec2 Region::UniformPoint(const std::function<double(int attempt, int axis)>& uniform) const {
  const Vec2 size = max - min;
  // An infinite size puts every draw at infinity (or NaN), never inside.
  FOA_CHECK(size.allFinite()) << "the region's size overflows";
  for (int attempt = 0;; ++attempt) {
    const Vec2 point = min + Vec2(uniform(attempt, 0), uniform(attempt, 1)).cwiseProduct(size);
    if (Contains(point)) return point;
  }
}

bool Region::IsValid(std::string* why) const {
  const auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (shape == Shape::kDisc) {
    if (!center.allFinite()) return fail("the centre must be finite");
    if (!(radius > 0) || !std::isfinite(radius)) return fail("the radius must be finite and > 0");
  } else {
    if (!min.allFinite() || !max.allFinite()) return fail("the corners must be finite");
    if (!(min.array() < max.array()).all()) return fail("min must be below max on both axes");
  }
  if (!(max - min).allFinite()) return fail("the size overflows");
  return true;
}

}  // namespace foa::simulation

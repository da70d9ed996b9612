// Plane geometry shared by the whole library: the 2-D vector and matrix
// types and the few primitives everything else is built from.
//
// Angles are in radians. The plane is the usual right-handed x-y plane;
// a heading of 0 looks along +x, pi/2 along +y.
#pragma once

#include <Eigen/Core>
// Mat2::determinant() and inverse() live in Eigen's LU module; without it a
// call still compiles but leaves an undefined symbol (a plugin would fail
// to load), so every user of Mat2 gets it here.
#include <Eigen/LU>

namespace foa {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Degrees to radians as d / 360 * 2 pi: exact for 360, 180, 90, 45, ...
inline constexpr double Radians(double degrees) { return degrees / 360.0 * kTwoPi; }

// z-component of the 3-D cross product: positive when b is counter-clockwise
// of a. |Cross(a, b)| = |a| |b| sin(angle between them).
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The angle wrapped to [-pi, pi): angle - 2 pi n for an integer n. An angle
// already in range is returned unchanged; pi maps to -pi; NaN or an infinite
// angle gives NaN.
double WrapAngle(double angle);

}  // namespace foa

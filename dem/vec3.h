#pragma once
// The DEM's own 3-vector: a plain aggregate of three doubles with inline arithmetic, so the pair
// loop compiles to straight-line code (no Eigen expression templates in the hot path).

#include <bit>
#include <cmath>
#include <cstdint>

/// Forces inlining of the small functions of the per-contact path (geometry, slot models): GCC's
/// heuristics otherwise keep several of them as calls inside the pair loop.
#define CHUTE_DEM_HOT [[gnu::always_inline]] inline

namespace chute::dem {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  [[gnu::always_inline]] constexpr Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  [[gnu::always_inline]] constexpr Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  [[gnu::always_inline]] constexpr Vec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

[[gnu::always_inline]] constexpr Vec3 operator+(Vec3 a, const Vec3& b) {
  return a += b;
}
[[gnu::always_inline]] constexpr Vec3 operator-(Vec3 a, const Vec3& b) {
  return a -= b;
}
[[gnu::always_inline]] constexpr Vec3 operator-(const Vec3& a) {
  return {-a.x, -a.y, -a.z};
}
[[gnu::always_inline]] constexpr Vec3 operator*(Vec3 a, double s) {
  return a *= s;
}
[[gnu::always_inline]] constexpr Vec3 operator*(double s, Vec3 a) {
  return a *= s;
}
[[gnu::always_inline]] constexpr Vec3 operator/(const Vec3& a, double s) {
  return {a.x / s, a.y / s, a.z / s};
}
[[gnu::always_inline]] constexpr double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
[[gnu::always_inline]] constexpr double norm2(const Vec3& a) {
  return dot(a, a);
}
[[gnu::always_inline]] inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
/// `pick ? a : b` per component: a select the vectoriser turns into a blend, not a branch.
[[gnu::always_inline]] constexpr Vec3 select(bool pick, const Vec3& a, const Vec3& b) {
  return {pick ? a.x : b.x, pick ? a.y : b.y, pick ? a.z : b.z};
}

/// `option ? a : b` for an option that is the same for every contact (a model switch). GCC 12
/// does not vectorise a ?: whose condition is loop-invariant; this bitwise blend is the same
/// value to the bit, and it does.
[[gnu::always_inline]] inline double choose(bool option, double a, double b) {
  const std::uint64_t m = option ? ~std::uint64_t{0} : std::uint64_t{0};
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) |
                               (std::bit_cast<std::uint64_t>(b) & ~m));
}
[[gnu::always_inline]] inline Vec3 choose(bool option, const Vec3& a, const Vec3& b) {
  return {choose(option, a.x, b.x), choose(option, a.y, b.y), choose(option, a.z, b.z)};
}

} // namespace chute::dem

// Forward-mode automatic differentiation: a value and its derivative along
// one direction, carried through the kernels that are written for a scalar
// type T (geometry.hpp). With T = double they are the kernels the generated
// code and the interpreter run; with T = Dual they give the exact derivative
// of the same arithmetic, for the linearisation of a drive (its Jacobian:
// one seed per state coordinate). Comparisons look at the value only, so a
// kernel takes the branch its value takes and differentiates that branch.
#pragma once

#include <cmath>
#include <limits>

namespace beltc::rt {

struct Dual {
  double value = 0;
  double tangent = 0;  // d value / d (the seeded direction)

  constexpr Dual() = default;
  constexpr Dual(double v) : value(v) {}  // a constant: no derivative
  constexpr Dual(double v, double t) : value(v), tangent(t) {}

  friend constexpr Dual operator+(const Dual& a, const Dual& b) {
    return {a.value + b.value, a.tangent + b.tangent};
  }
  friend constexpr Dual operator-(const Dual& a, const Dual& b) {
    return {a.value - b.value, a.tangent - b.tangent};
  }
  friend constexpr Dual operator-(const Dual& a) { return {-a.value, -a.tangent}; }
  friend constexpr Dual operator*(const Dual& a, const Dual& b) {
    return {a.value * b.value, a.tangent * b.value + a.value * b.tangent};
  }
  friend constexpr Dual operator/(const Dual& a, const Dual& b) {
    const double q = a.value / b.value;
    return {q, (a.tangent - q * b.tangent) / b.value};
  }

  friend constexpr bool operator<(const Dual& a, const Dual& b) { return a.value < b.value; }
  friend constexpr bool operator>(const Dual& a, const Dual& b) { return a.value > b.value; }
  friend constexpr bool operator<=(const Dual& a, const Dual& b) { return a.value <= b.value; }
  friend constexpr bool operator>=(const Dual& a, const Dual& b) { return a.value >= b.value; }
  friend constexpr bool operator==(const Dual& a, const Dual& b) { return a.value == b.value; }
};

inline Dual abs(const Dual& x) {
  return x.value < 0 ? -x : x;
}

// d sqrt(x) = dx / (2 sqrt x); at x = 0 the derivative of a constant zero
// is 0 (not 0 / 0), and that of a varying one infinite.
inline Dual sqrt(const Dual& x) {
  const double r = std::sqrt(x.value);
  if (r == 0) return {0.0, x.tangent == 0 ? 0.0 : std::numeric_limits<double>::infinity()};
  return {r, x.tangent / (2 * r)};
}

inline Dual sin(const Dual& x) {
  return {std::sin(x.value), std::cos(x.value) * x.tangent};
}
inline Dual cos(const Dual& x) {
  return {std::cos(x.value), -std::sin(x.value) * x.tangent};
}
inline Dual asin(const Dual& x) {
  return {std::asin(x.value), x.tangent / std::sqrt(1 - x.value * x.value)};
}
// d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
inline Dual atan2(const Dual& y, const Dual& x) {
  const double r2 = x.value * x.value + y.value * y.value;
  return {std::atan2(y.value, x.value), (x.value * y.tangent - y.value * x.tangent) / r2};
}

// fmod(x, p) = x - k p for the whole number k: d fmod = dx.
inline Dual fmod(const Dual& x, double period) {
  return {std::fmod(x.value, period), x.tangent};
}

// remainder(x, p) = x - k p for the whole number k nearest x / p: d = dx.
inline Dual remainder(const Dual& x, double period) {
  return {std::remainder(x.value, period), x.tangent};
}

inline Dual exp(const Dual& x) {
  const double e = std::exp(x.value);
  return {e, e * x.tangent};
}

// d x^e = e x^(e-1) dx, for the exponent a constant; 0 where x = 0 and
// e > 1 (a clutch's c |psi|^e at psi = 0), not 0 * infinity.
inline Dual pow(const Dual& x, double exponent) {
  const double v = std::pow(x.value, exponent);
  if (x.tangent == 0) return {v, 0.0};
  return {v, exponent * std::pow(x.value, exponent - 1) * x.tangent};
}

}  // namespace beltc::rt

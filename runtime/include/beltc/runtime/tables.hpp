// Interpolation in tables: amplitudes over engine speed, load torques over
// time or over a pulley's angle. Keys increase strictly (the checker ensures
// it).
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include "beltc/runtime/scalar.hpp"

namespace beltc::rt {

// Piecewise linear; constant beyond the first and the last key.
// (On the state's scalar type T, scalar.hpp: a load over the pulley's
// speed; an integer x is taken as a double, by the overload below.)
template <StateScalar T>
T interpolateClamped(std::span<const double> keys, std::span<const double> values, const T& x) {
  const std::size_t n = keys.size();
  if (n == 1 || x <= keys[0]) return values[0];
  if (x >= keys[n - 1]) return values[n - 1];
  std::size_t lo = 0, hi = n - 1;  // keys[lo] < x < keys[hi]
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (keys[mid] <= x ? lo : hi) = mid;
  }
  const T w = (x - keys[lo]) / (keys[hi] - keys[lo]);
  return values[lo] + w * (values[hi] - values[lo]);
}
inline double interpolateClamped(std::span<const double> keys, std::span<const double> values,
                                 double x) {
  return interpolateClamped<double>(keys, values, x);
}

// Piecewise linear and periodic with `period`: keys lie in [0, period), and
// the segment from the last key wraps round to the first.
// (On the state's scalar type T: a load over the pulley's angle; rt::Dual
// has fmod, its derivative that of x.)
template <StateScalar T>
T interpolatePeriodic(std::span<const double> keys, std::span<const double> values, double period,
                      const T& x) {
  using std::fmod;
  const std::size_t n = keys.size();
  if (n == 1) return values[0];
  T phase = fmod(x, period);
  if (phase < 0) phase = phase + period;
  if (phase < keys[0] || phase >= keys[n - 1]) {
    const double start = keys[n - 1];
    const double width = keys[0] + period - start;
    const T offset = phase >= start ? phase - start : phase + period - start;
    return values[n - 1] + offset / width * (values[0] - values[n - 1]);
  }
  return interpolateClamped(keys, values, phase);
}

// The mean over one period of the periodic piecewise linear function.
inline double periodicMean(std::span<const double> keys, std::span<const double> values,
                           double period) {
  const std::size_t n = keys.size();
  if (n == 1) return values[0];
  double integral = 0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    integral += 0.5 * (values[i] + values[i + 1]) * (keys[i + 1] - keys[i]);
  integral += 0.5 * (values[n - 1] + values[0]) * (keys[0] + period - keys[n - 1]);
  return integral / period;
}

}  // namespace beltc::rt

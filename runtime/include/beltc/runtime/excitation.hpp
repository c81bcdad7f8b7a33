// Crank excitation (physics.md §8, paper §2.2): the crank angle deviates from
// uniform rotation by a Fourier series over engine orders or by a measured
// periodic series. theta(t) = Omega t + deviation(t).
#pragma once

#include <cmath>
#include <span>
#include <vector>

namespace beltc::rt {

// Deviation of the crank from uniform rotation: angle (rad) and rate (rad/s).
struct CrankMotion {
  double angle = 0;
  double rate = 0;
};

// One engine order at one operating point (see harmonic()).
struct HarmonicCoefficients {
  int halfOrders;    // the engine order times two (orders are multiples of 1/2)
  double amplitude;  // peak crank angle, rad
  double sinPhase, cosPhase;
};

inline HarmonicCoefficients harmonic(double order, double amplitude, double phase) {
  return {static_cast<int>(std::lround(2 * order)), amplitude, std::sin(phase), std::cos(phase)};
}

// deviation(t) = sum_k A_k sin(k Omega t + phi_k). One sincos of the
// half-order angle Omega t / 2 gives every multiple by complex powers
// (binary exponentiation: a short dependency chain per order, and the orders
// independent of each other), which is cheaper than a sincos per order.
inline CrankMotion orderExcitation(std::span<const HarmonicCoefficients> harmonics,
                                   double crankSpeed, double t) {
  CrankMotion m;
  const double half = 0.5 * crankSpeed * t;
  const double s1 = std::sin(half), c1 = std::cos(half);
  for (const HarmonicCoefficients& h : harmonics) {
    double s = 0, c = 1;      // sin and cos of n * half, n the bits taken so far
    double ps = s1, pc = c1;  // sin and cos of 2^i * half
    for (int n = h.halfOrders; n > 0; n >>= 1) {
      if (n & 1) {
        const double next = s * pc + c * ps;
        c = c * pc - s * ps;
        s = next;
      }
      const double twice = 2 * ps * pc;
      pc = pc * pc - ps * ps;
      ps = twice;
    }
    const double frequency = 0.5 * h.halfOrders * crankSpeed;
    m.angle += h.amplitude * (s * h.cosPhase + c * h.sinPhase);
    m.rate += h.amplitude * frequency * (c * h.cosPhase - s * h.sinPhase);
  }
  return m;
}

// A periodic cubic spline (twice continuously differentiable, also across the
// period): the measured crank angle deviation over the nominal crank angle.
class PeriodicSpline {
 public:
  PeriodicSpline() = default;
  // knots strictly increasing within [knots[0], knots[0] + period).
  PeriodicSpline(std::span<const double> knots, std::span<const double> values, double period);

  struct Sample {
    double value;
    double slope;
    double curvature;
  };
  Sample evaluate(double x) const;
  double period() const { return period_; }

 private:
  std::vector<double> knots_;      // n + 1: the first knot repeated one period on
  std::vector<double> values_;     // n + 1
  std::vector<double> curvature_;  // second derivatives, n + 1
  double period_ = 0;
};

// The crank motion from a measured cycle at crank speed Omega: the series is
// over the nominal crank angle Omega t.
inline CrankMotion seriesExcitation(const PeriodicSpline& series, double crankSpeed, double t) {
  const PeriodicSpline::Sample s = series.evaluate(crankSpeed * t);
  return {s.value, s.slope * crankSpeed};
}

// The crank's angular acceleration (what a clutch held to the crank
// follows), d2(delta theta)/dt2 of the orders or of the measured cycle.
inline double orderAcceleration(std::span<const HarmonicCoefficients> harmonics, double crankSpeed,
                                double t) {
  double a = 0;
  for (const HarmonicCoefficients& h : harmonics) {
    const double frequency = 0.5 * h.halfOrders * crankSpeed;
    const double phase = frequency * t;
    a -= h.amplitude * frequency * frequency *
         (std::sin(phase) * h.cosPhase + std::cos(phase) * h.sinPhase);
  }
  return a;
}
inline double seriesAcceleration(const PeriodicSpline& series, double crankSpeed, double t) {
  return series.evaluate(crankSpeed * t).curvature * crankSpeed * crankSpeed;
}

}  // namespace beltc::rt

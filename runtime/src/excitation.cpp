#include "beltc/runtime/excitation.hpp"

#include <algorithm>
#include <stdexcept>

namespace beltc::rt {

namespace {

// Solves the cyclic tridiagonal system
//   sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i]   (indices mod n)
// by the Sherman-Morrison formula around the Thomas algorithm.
std::vector<double> solveCyclicTridiagonal(std::vector<double> sub, std::vector<double> diag,
                                           std::vector<double> super, std::vector<double> rhs) {
  const std::size_t n = diag.size();
  // A = T + u v^T with u = (gamma, 0, ..., 0, sub[0])... the standard choice:
  // u = (gamma, 0, ..., super[n-1]), v = (1, 0, ..., sub[0] / gamma).
  const double gamma = -diag[0];
  const double cornerTop = sub[0];           // A[0][n-1]
  const double cornerBottom = super[n - 1];  // A[n-1][0]
  diag[0] -= gamma;
  diag[n - 1] -= cornerBottom * cornerTop / gamma;
  auto thomas = [&](std::vector<double> r) {
    std::vector<double> c(n), x(n);
    double denominator = diag[0];
    x[0] = r[0] / denominator;
    for (std::size_t i = 1; i < n; ++i) {
      c[i] = super[i - 1] / denominator;
      denominator = diag[i] - sub[i] * c[i];
      x[i] = (r[i] - sub[i] * x[i - 1]) / denominator;
    }
    for (std::size_t i = n - 1; i-- > 0;) x[i] -= c[i + 1] * x[i + 1];
    return x;
  };
  const std::vector<double> y = thomas(rhs);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = cornerBottom;
  const std::vector<double> z = thomas(u);
  const double vy = y[0] + cornerTop / gamma * y[n - 1];
  const double vz = z[0] + cornerTop / gamma * z[n - 1];
  const double factor = vy / (1.0 + vz);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = y[i] - factor * z[i];
  return x;
}

}  // namespace

PeriodicSpline::PeriodicSpline(std::span<const double> knots, std::span<const double> values,
                               double period)
    : period_(period) {
  const std::size_t n = knots.size();
  if (n < 3 || values.size() != n || !(period > 0))
    throw std::invalid_argument("a periodic spline needs at least 3 knots and a positive period");
  knots_.assign(knots.begin(), knots.end());
  values_.assign(values.begin(), values.end());
  knots_.push_back(knots[0] + period);
  values_.push_back(values[0]);
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = knots_[i + 1] - knots_[i];
  // Continuity of the first derivative at every knot, cyclically:
  // h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1]
  //   = 6 ((y[i+1] - y[i]) / h[i] - (y[i] - y[i-1]) / h[i-1])
  std::vector<double> sub(n), diag(n), super(n), rhs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t previous = (i + n - 1) % n;
    const double hPrevious = h[previous];
    const double yPrevious = values_[previous];
    sub[i] = hPrevious;
    diag[i] = 2 * (hPrevious + h[i]);
    super[i] = h[i];
    rhs[i] = 6 * ((values_[i + 1] - values_[i]) / h[i] - (values_[i] - yPrevious) / hPrevious);
  }
  curvature_ = solveCyclicTridiagonal(sub, diag, super, rhs);
  curvature_.push_back(curvature_[0]);
}

PeriodicSpline::Sample PeriodicSpline::evaluate(double x) const {
  double phase = std::fmod(x - knots_[0], period_);
  if (phase < 0) phase += period_;
  const double at = knots_[0] + phase;
  // The segment [knots_[i], knots_[i + 1]) holding `at`.
  const auto upper = std::upper_bound(knots_.begin(), knots_.end() - 1, at);
  const std::size_t i = static_cast<std::size_t>(upper - knots_.begin()) - 1;
  const double h = knots_[i + 1] - knots_[i];
  const double a = (knots_[i + 1] - at) / h;
  const double b = (at - knots_[i]) / h;
  const double value =
      a * values_[i] + b * values_[i + 1] +
      ((a * a * a - a) * curvature_[i] + (b * b * b - b) * curvature_[i + 1]) * h * h / 6;
  const double slope = (values_[i + 1] - values_[i]) / h - (3 * a * a - 1) * h * curvature_[i] / 6 +
                       (3 * b * b - 1) * h * curvature_[i + 1] / 6;
  return {value, slope, a * curvature_[i] + b * curvature_[i + 1]};
}

}  // namespace beltc::rt

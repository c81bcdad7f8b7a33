#include "beltc/runtime/linear.hpp"

#include <cmath>
#include <utility>

namespace beltc::rt {

bool DenseLu::factor(int n, std::vector<double> matrix) {
  n_ = n;
  lu_ = std::move(matrix);
  pivot_.assign(static_cast<std::size_t>(n), 0);
  const auto at = [&](int r, int c) -> double& { return lu_[static_cast<std::size_t>(r * n + c)]; };
  double scale = 0;
  for (const double v : lu_) scale = std::fmax(scale, std::fabs(v));
  if (!(scale > 0)) return n == 0;
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int r = k + 1; r < n; ++r)
      if (std::fabs(at(r, k)) > std::fabs(at(p, k))) p = r;
    if (!(std::fabs(at(p, k)) > 1e-13 * scale)) return false;
    pivot_[static_cast<std::size_t>(k)] = p;
    if (p != k)
      for (int c = 0; c < n; ++c) std::swap(at(k, c), at(p, c));
    for (int r = k + 1; r < n; ++r) {
      at(r, k) /= at(k, k);
      for (int c = k + 1; c < n; ++c) at(r, c) -= at(r, k) * at(k, c);
    }
  }
  return true;
}

void DenseLu::solve(std::vector<double>& b) const {
  const int n = n_;
  const auto at = [&](int r, int c) { return lu_[static_cast<std::size_t>(r * n + c)]; };
  // The row swaps were applied to whole rows (the multipliers too), so all of
  // them act on b before the forward substitution: P A = L U.
  for (int k = 0; k < n; ++k)
    std::swap(b[static_cast<std::size_t>(k)],
              b[static_cast<std::size_t>(pivot_[static_cast<std::size_t>(k)])]);
  for (int k = 0; k < n; ++k)
    for (int r = k + 1; r < n; ++r)
      b[static_cast<std::size_t>(r)] -= at(r, k) * b[static_cast<std::size_t>(k)];
  for (int k = n - 1; k >= 0; --k) {
    double sum = b[static_cast<std::size_t>(k)];
    for (int c = k + 1; c < n; ++c) sum -= at(k, c) * b[static_cast<std::size_t>(c)];
    b[static_cast<std::size_t>(k)] = sum / at(k, k);
  }
}

namespace {
double maxNorm(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m = std::fmax(m, std::fabs(x));
  return m;
}
bool finite(const std::vector<double>& v) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

namespace {
// The equation of largest |r_i| / scale_i (scale 1 where unknown).
int worstOf(const std::vector<double>& r, const std::vector<double>& scale) {
  int worst = -1;
  double largest = -1;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double s = i < scale.size() && scale[i] > 0 ? scale[i] : 1.0;
    const double size = std::isfinite(r[i]) ? std::fabs(r[i]) / s : HUGE_VAL;
    if (size > largest) largest = size, worst = static_cast<int>(i);
  }
  return worst;
}
}  // namespace

NewtonResult solveNewton(
    std::vector<double>& x,
    const std::function<bool(const std::vector<double>&, std::vector<double>&)>& residual) {
  NewtonResult result;
  const int n = static_cast<int>(x.size());
  std::vector<double> r, trial, correction, next, jacobian(static_cast<std::size_t>(n * n));
  if (!residual(x, r) || !finite(r)) {
    result.why = "the equations cannot be evaluated at the nominal layout";
    return result;
  }
  if (maxNorm(r) == 0) {
    result.converged = true;
    return result;
  }
  DenseLu lu;
  double damping = 1;
  // Each row's largest Jacobian entry, to compare residuals of unlike rows.
  std::vector<double> rowScale(static_cast<std::size_t>(n), 0.0);
  const auto fail = [&](const char* why) {
    result.why = why;
    result.worstEquation = worstOf(r, rowScale);
    return result;
  };
  for (; result.iterations < 50; ++result.iterations) {
    for (int j = 0; j < n; ++j) {
      std::vector<double> perturbed = x;
      const double h = 1e-8 * std::fmax(1.0, std::fabs(x[static_cast<std::size_t>(j)]));
      perturbed[static_cast<std::size_t>(j)] += h;
      if (!residual(perturbed, trial) || !finite(trial))
        return fail("the equations cannot be evaluated next to the current estimate");
      for (int i = 0; i < n; ++i)
        jacobian[static_cast<std::size_t>(i * n + j)] =
            (trial[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(i)]) / h;
    }
    std::fill(rowScale.begin(), rowScale.end(), 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        rowScale[static_cast<std::size_t>(i)] =
            std::fmax(rowScale[static_cast<std::size_t>(i)],
                      std::fabs(jacobian[static_cast<std::size_t>(i * n + j)]));
    if (!lu.factor(n, jacobian)) return fail("the Jacobian is singular");
    correction = r;
    lu.solve(correction);
    const double size = maxNorm(correction);
    const double scale = 1 + maxNorm(x);
    if (size <= 1e-14 * scale) {
      result.converged = true;
      return result;
    }
    // A damped step is accepted when the simplified correction at the trial
    // point (with the same Jacobian) is smaller than the full one -- the
    // natural monotonicity test -- or when the residual, each row scaled by
    // the row's largest Jacobian entry, falls (the test alone stalls where the
    // Jacobian is ill-conditioned, e.g. a heavy pulley next to light ones).
    const auto scaledNorm = [&](const std::vector<double>& v) {
      double m = 0;
      for (int i = 0; i < n; ++i)
        m = std::fmax(
            m, std::fabs(v[static_cast<std::size_t>(i)]) / rowScale[static_cast<std::size_t>(i)]);
      return m;
    };
    const double residualSize = scaledNorm(r);
    damping = std::fmin(1.0, 2 * damping);
    bool accepted = false;
    for (int halving = 0; halving < 40 && !accepted; ++halving, damping *= 0.5) {
      std::vector<double> candidate = x;
      for (int i = 0; i < n; ++i)
        candidate[static_cast<std::size_t>(i)] -= damping * correction[static_cast<std::size_t>(i)];
      if (!residual(candidate, trial) || !finite(trial)) continue;
      next = trial;
      lu.solve(next);
      if (maxNorm(next) <= (1 - damping / 4) * size || scaledNorm(trial) < residualSize) {
        x = candidate;
        r = trial;
        accepted = true;
        if (damping == 1 && maxNorm(next) <= 1e-13 * scale) {
          result.converged = true;
          ++result.iterations;
          return result;
        }
        break;
      }
    }
    if (!accepted) return fail("no damped Newton step reduces the correction");
  }
  return fail("no convergence in 50 iterations");
}

}  // namespace beltc::rt

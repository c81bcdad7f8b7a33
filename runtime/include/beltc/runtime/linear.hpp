// Small dense linear algebra for Newton's method (the static equilibrium).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace beltc::rt {

// LU factors with partial pivoting of an n x n matrix (row-major), kept for
// several right-hand sides.
class DenseLu {
 public:
  // False if the matrix is singular (to working precision).
  bool factor(int n, std::vector<double> matrix);
  // Solves A x = b in place.
  void solve(std::vector<double>& b) const;

 private:
  int n_ = 0;
  std::vector<double> lu_;
  std::vector<int> pivot_;
};

// Newton's method for R(x) = 0 with Deuflhard's natural monotonicity test
// (the step is damped until the next Newton correction, with the same
// Jacobian, shrinks): affine invariant, so that residuals of very different
// scales (pulley and arm accelerations) need no weighting. The Jacobian comes
// from forward differences; it only steers the iteration. `residual` returns
// false where R cannot be evaluated (e.g. a pulley moved into another).
struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  std::string why;  // when not converged
  // When not converged: the equation whose residual is largest at the last
  // estimate, each scaled by its row's largest Jacobian entry (a residual
  // acceleration per unit of its stiffest coordinate), or -1.
  int worstEquation = -1;
};
NewtonResult solveNewton(
    std::vector<double>& x,
    const std::function<bool(const std::vector<double>&, std::vector<double>&)>& residual);

}  // namespace beltc::rt

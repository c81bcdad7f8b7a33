// Forward-mode derivatives (dual.hpp) of the span geometry's kernels
// against central differences of the same kernels in double and against the
// partials the kernels state: the exact derivatives a linearisation of a
// drive will be built from.
#include "beltc/runtime/dual.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "beltc/runtime/geometry.hpp"

namespace beltc {
namespace {

using rt::Dual;

// To the last few bits (EXPECT_DOUBLE_EQ: 4 units in the last place).
TEST(Dual, ArithmeticAndFunctionsCarryTheirDerivatives) {
  const Dual x(0.7, 1), y(-1.3, 0);
  EXPECT_DOUBLE_EQ((x * x).tangent, 1.4);
  EXPECT_DOUBLE_EQ((x / y).tangent, 1 / -1.3);
  EXPECT_DOUBLE_EQ((y / x).tangent, 1.3 / (0.7 * 0.7));
  EXPECT_DOUBLE_EQ((3.0 - x).tangent, -1);
  EXPECT_DOUBLE_EQ(rt::sin(x).tangent, std::cos(0.7));
  EXPECT_DOUBLE_EQ(rt::cos(x).tangent, -std::sin(0.7));
  EXPECT_DOUBLE_EQ(rt::asin(Dual(0.5, 1)).tangent, 1 / std::sqrt(0.75));
  EXPECT_DOUBLE_EQ(rt::sqrt(x).tangent, 1 / (2 * std::sqrt(0.7)));
  // d atan2(y, x) / dx = -y / (x^2 + y^2).
  EXPECT_DOUBLE_EQ(rt::atan2(y, x).tangent, 1.3 / (0.7 * 0.7 + 1.3 * 1.3));
  EXPECT_DOUBLE_EQ(rt::abs(Dual(-2, 1)).tangent, -1);
  // sqrt at zero: a constant zero has no derivative, a varying one an infinite one.
  EXPECT_EQ(rt::sqrt(Dual(0, 0)).tangent, 0);
  EXPECT_EQ(rt::sqrt(Dual(0, 1)).tangent, std::numeric_limits<double>::infinity());
  // Comparisons look at the value.
  EXPECT_TRUE(Dual(1, -5) > 0.5);
  EXPECT_TRUE(Dual(1, 5) == Dual(1, -5));
}

// The turn d of a direction: d/dd (cos(a0 + d), sin(a0 + d)) = (-sin, cos),
// in the series branch (|d| <= 1/4) and in libm's.
TEST(Dual, RotatedDirectionHasTheDerivativeOfItsAngle) {
  const double a0 = 0.9;
  for (const double d : {0.01, -0.2, 0.25, 0.4, -2.0}) {
    const rt::BasicDirection<Dual> r = rt::rotated(rt::direction(a0), Dual(d, 1));
    EXPECT_NEAR(r.cos.tangent, -std::sin(a0 + d), 1e-15) << d;
    EXPECT_NEAR(r.sin.tangent, std::cos(a0 + d), 1e-15) << d;
    // The values are the double kernel's, bit for bit.
    EXPECT_EQ(r.cos.value, rt::rotated(rt::direction(a0), d).cos) << d;
  }
}

// The span from a to b with its inputs (the centres and the belt
// displacements at its ends) seeded one at a time: the derivative of every
// output against central differences of the double kernel (h = 1e-6 m: a
// truncation of h^2 l''' ~ 1e-13 and a rounding of 1e-16 / h ~ 1e-10), and
// the stretch's derivative against the partials the kernel returns (e and
// -e by the centres, +-1 by the displacements), to rounding.
void expectExactPartials(rt::Point a, rt::Point b, double rhoA, double rhoB, rt::Point bMoved) {
  const rt::SpanReference reference = rt::spanReference(a, b, rhoA, rhoB);
  std::array<double, 6> at = {a.x, a.y, bMoved.x, bMoved.y, 0.002, -0.001};
  const auto evaluate = [&](const std::array<double, 6>& v) {
    return rt::spanStretchPartials(rt::Point{v[0], v[1]}, rt::Point{v[2], v[3]}, rhoA, rhoB,
                                   reference, v[4], v[5]);
  };
  const rt::SpanStretchPartials base = evaluate(at);
  const std::array<double, 6> statedPartials = {base.byLeavingCenter.x,  base.byLeavingCenter.y,
                                                base.byArrivingCenter.x, base.byArrivingCenter.y,
                                                base.byLeaving,          base.byArriving};
  for (std::size_t k = 0; k < at.size(); ++k) {
    std::array<Dual, 6> seeded;
    for (std::size_t i = 0; i < at.size(); ++i) seeded[i] = Dual(at[i], i == k ? 1 : 0);
    const rt::BasicSpanStretchPartials<Dual> d = rt::spanStretchPartials(
        rt::BasicPoint<Dual>{seeded[0], seeded[1]}, rt::BasicPoint<Dual>{seeded[2], seeded[3]},
        rhoA, rhoB, reference, seeded[4], seeded[5]);
    const double h = 1e-6;
    std::array<double, 6> plus = at, minus = at;
    plus[k] += h;
    minus[k] -= h;
    const rt::SpanStretchPartials p = evaluate(plus), m = evaluate(minus);
    const auto central = [&](double up, double down) { return (up - down) / (2 * h); };
    EXPECT_NEAR(d.stretch.tangent, central(p.stretch, m.stretch), 1e-8) << k;
    EXPECT_NEAR(d.length.tangent, central(p.length, m.length), 1e-8) << k;
    EXPECT_NEAR(d.direction.tangent, central(p.direction, m.direction), 1e-8) << k;
    EXPECT_NEAR(d.unit.x.tangent, central(p.unit.x, m.unit.x), 1e-8) << k;
    EXPECT_NEAR(d.unit.y.tangent, central(p.unit.y, m.unit.y), 1e-8) << k;
    EXPECT_NEAR(d.stretch.tangent, statedPartials[k], 1e-14) << k;
    // The values are the double kernel's, bit for bit.
    EXPECT_EQ(d.stretch.value, base.stretch) << k;
    EXPECT_EQ(d.direction.value, base.direction) << k;
  }
}

TEST(Dual, SpanStretchPartialsAreExactForASmallTurn) {
  // An inner and a back-side pulley; the arriving centre moved by a few mm:
  // the turn is in angleNearZero's series branch.
  expectExactPartials({0, 0}, {0.3, 0.05}, 0.06, -0.03, {0.303, 0.047});
}

TEST(Dual, SpanStretchPartialsAreExactForALargeTurn) {
  // The arriving centre swung far round (a turn of about 0.5 rad: libm's
  // atan2 branch).
  const double g = 0.5;
  const rt::Point b{0.3, 0.05},
      moved{0.3 * std::cos(g) - 0.05 * std::sin(g), 0.3 * std::sin(g) + 0.05 * std::cos(g)};
  expectExactPartials({0, 0}, b, 0.06, 0.04, moved);
  EXPECT_GT(g, std::atan(0.125));
}

}  // namespace
}  // namespace beltc

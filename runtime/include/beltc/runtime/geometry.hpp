// Belt geometry (physics.md §2, paper eqs 1-3): the common tangent of two
// pulleys, tangent points, wrap angles and the stretch of a span. Written once
// for the lowering (nominal layout) and for the run-time kernels (moving
// centres). The run-time kernels take the scalar type T of the state: double
// as the generated code and the interpreter run them, rt::Dual (dual.hpp)
// for their exact derivatives; parameters (radii, the nominal layout) stay
// double.
//
// Sign convention: each pulley has a rotation sense s = +1 (counter-clockwise)
// or -1 (clockwise) and a signed radius rho = s * r. A span leaves pulley a and
// arrives at pulley b with unit direction e = (cos g, sin g) and left normal
// n = (-sin g, cos g). The tangent points are c_a - rho_a n and c_b - rho_b n,
// so with x_M = c_b - c_a and drho = rho_a - rho_b:
//     |x_M|^2 = l^2 + drho^2,   g = atan2(x_M) + asin(drho / |x_M|)      (1), (2)
#pragma once

#include <cmath>
#include <numbers>
#include <type_traits>

#include "beltc/runtime/scalar.hpp"

namespace beltc::rt {

template <class T>
struct BasicPoint {
  T x = 0, y = 0;
};
using Point = BasicPoint<double>;

template <class T>
struct Tangent {
  T length;     // l, eq. (2)
  T direction;  // g, the angle of the direction of belt travel, eq. (1)
  bool exists;  // false when one circle lies inside the other (no common tangent)
};

// The span from a to b. `dx, dy` = c_b - c_a.
template <StateScalar T>
Tangent<T> commonTangent(const T& dx, const T& dy, const T& rhoA, const T& rhoB) {
  using std::asin, std::atan2, std::sqrt;
  const T distanceSquared = dx * dx + dy * dy;
  const T drho = rhoA - rhoB;
  const T lengthSquared = distanceSquared - drho * drho;
  if (!(lengthSquared > 0)) return {T(0), T(0), false};
  const T distance = sqrt(distanceSquared);
  return {sqrt(lengthSquared), atan2(dy, dx) + asin(drho / distance), true};
}

// The tangent point on a pulley with centre c and signed radius rho for a span
// of direction g: c - rho * n.
inline Point tangentPoint(Point center, double rho, double direction) {
  return {center.x + rho * std::sin(direction), center.y - rho * std::cos(direction)};
}

// Wraps an angle to [0, 2*pi).
inline double wrapPositive(double angle) {
  constexpr double twoPi = 2 * std::numbers::pi;
  double a = std::fmod(angle, twoPi);
  if (a < 0) a += twoPi;
  return a;
}

// Wrap angle of a pulley of rotation sense s between the arriving span
// (direction gIn) and the leaving span (gOut): the tangent points turn with
// the span directions, so the wrap is s * (gOut - gIn) taken in [0, 2*pi).
inline double wrapAngle(int sense, double directionIn, double directionOut) {
  return wrapPositive(sense * (directionOut - directionIn));
}

// ------------------------------------------------- angles near a reference
// The run-time geometry measures angles as small deviations from the nominal
// layout: a span's turn from its reference direction, an arm's swing from its
// nominal angle. Their sine, cosine and arc tangent come from the Taylor
// series where the deviation is small (no range reduction, a dozen
// multiply-adds) and from libm elsewhere. Within the series' range the
// truncation error is below 1e-17 relative, under the rounding of libm's own
// result (tested against libm to a few ulp in tests/unit/geometry_test.cpp).

// The direction (cos a, sin a) of an angle a.
template <class T>
struct BasicDirection {
  T cos = 1, sin = 0;
};
using Direction = BasicDirection<double>;

inline Direction direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

// The angle of (x, y), y / x small: atan2(y, x). For |y| <= x / 8 the odd
// series atan u = u - u^3/3 + ... to u^17/17 (remainder < u^19/19, relative
// u^18/19 < 3e-18).
template <StateScalar T>
T angleNearZero(const T& y, const T& x) {
  using std::abs, std::atan2;
  if (x > 0 && abs(y) <= 0.125 * x) {
    const T u = y / x, v = u * u;
    constexpr double c3 = -1.0 / 3, c5 = 1.0 / 5, c7 = -1.0 / 7, c9 = 1.0 / 9, c11 = -1.0 / 11,
                     c13 = 1.0 / 13, c15 = -1.0 / 15, c17 = 1.0 / 17;
    return u + u * v * (c3 + v * (c5 + v * (c7 + v * (c9 + v * (c11 + v * (c13 + v * (c15 + v * c17)))))));
  }
  return atan2(y, x);
}

// The direction of a0 + d from the direction of a0: a rotation by d. For
// |d| <= 1/4 rad, sin d to d^11 / 11! and cos d to d^12 / 12! (remainders
// below 1e-17 relative).
template <StateScalar T>
BasicDirection<T> rotated(Direction reference, const T& d) {
  using std::abs, std::cos, std::sin;
  T c, s;
  if (abs(d) <= 0.25) {
    const T v = d * d;
    s = d + d * v * (-1.0 / 6 + v * (1.0 / 120 + v * (-1.0 / 5040 + v * (1.0 / 362880 + v * (-1.0 / 39916800)))));
    c = 1.0 + v * (-0.5 + v * (1.0 / 24 + v * (-1.0 / 720 + v * (1.0 / 40320 + v * (-1.0 / 3628800 + v * (1.0 / 479001600))))));
  } else {
    c = cos(d);
    s = sin(d);
  }
  return {reference.cos * c - reference.sin * s, reference.sin * c + reference.cos * s};
}

// Stretch of a span relative to the reference configuration, eq. (3):
//     dl = (l - l0) + r_a dphi_a - r_b dphi_b + (u_b - u_a)
// Both tangent points turn with the span direction g, in the rotation sense of
// their pulley: r_a dphi_a - r_b dphi_b = (rho_a - rho_b) (g - g0).
// u = r * rotation deviation (+ slip) is the belt displacement at each end.
template <StateScalar T>
constexpr T spanStretch(const T& length, const T& turn, double referenceLength, double drho,
                        const std::type_identity_t<T>& uLeave,
                        const std::type_identity_t<T>& uArrive) {
  return (length - referenceLength) + drho * turn + (uArrive - uLeave);
}

// A span in the nominal layout: its free length l0, direction g0 and unit
// vector of belt travel e0 = (cos g0, sin g0).
struct SpanReference {
  double length, direction;
  Point unit;
};

// The unit vector of belt travel without trigonometry: from x_M = l e - drho n
// (the tangent points, eq. 1) with n = (-e_y, e_x),
//     e = (l x_M.x - drho x_M.y, drho x_M.x + l x_M.y) / |x_M|^2.
template <StateScalar T>
BasicPoint<T> spanUnit(const T& x, const T& y, const std::type_identity_t<T>& length, double drho,
                       const std::type_identity_t<T>& distanceSquared) {
  return {(length * x - drho * y) / distanceSquared, (drho * x + length * y) / distanceSquared};
}

// The reference of the span from a to b, computed as spanStretchPartials
// computes the current geometry, so that a span between fixed centres has no
// turn and no stretch, exactly.
inline SpanReference spanReference(Point leavingCenter, Point arrivingCenter, double rhoLeaving,
                                   double rhoArriving) {
  const double x = arrivingCenter.x - leavingCenter.x, y = arrivingCenter.y - leavingCenter.y;
  const Tangent<double> t = commonTangent(x, y, rhoLeaving, rhoArriving);
  return {t.length, t.direction,
          t.exists ? spanUnit(x, y, t.length, rhoLeaving - rhoArriving, x * x + y * y)
                   : Point{std::cos(t.direction), std::sin(t.direction)}};
}

// A span's stretch (eq. 3) with its exact partial derivatives with respect to
// the belt displacements at both ends and the positions of both pulley
// centres. The generalised forces follow by virtual work,
// Q_q = -F * d(stretch)/dq (physics.md §2).
//
// The geometry without trigonometry: e by spanUnit, and the turn g - g0 as
// the angle from e0 to e (continuous through g = +-pi; angleNearZero).
// The partials with respect to the centres are e itself: with de = n dg and
// dn = -e dg, dx_M = (dl + drho dg) e + l dg n, so d(l + drho g) = e . dx_M,
// i.e. d(stretch)/dc_b = e and d(stretch)/dc_a = -e (the belt is pulled along
// the span; moving a centre across it only turns the span).
template <class T>
struct BasicSpanStretchPartials {
  T stretch;
  T length, direction;                              // current l and g
  BasicPoint<T> unit;                               // current e
  T byLeaving, byArriving;                          // d stretch / d u_a, d u_b
  BasicPoint<T> byLeavingCenter, byArrivingCenter;  // d stretch / d c_a, d c_b
};
using SpanStretchPartials = BasicSpanStretchPartials<double>;

template <StateScalar T>
BasicSpanStretchPartials<T> spanStretchPartials(const BasicPoint<T>& leavingCenter,
                                                const BasicPoint<T>& arrivingCenter,
                                                double rhoLeaving, double rhoArriving,
                                                const SpanReference& reference,
                                                const std::type_identity_t<T>& uLeaving,
                                                const std::type_identity_t<T>& uArriving) {
  using std::sqrt;
  const T x = arrivingCenter.x - leavingCenter.x, y = arrivingCenter.y - leavingCenter.y;
  const T distanceSquared = x * x + y * y;
  const double drho = rhoLeaving - rhoArriving;
  // Without a common tangent (one pulley inside the other: an infeasible
  // state the static equilibrium reports) the span is taken as of length 0.
  const T lengthSquared = distanceSquared - drho * drho;
  const T length = lengthSquared > 0 ? sqrt(lengthSquared) : T(0.0);
  const BasicPoint<T> e = distanceSquared > 0 ? spanUnit(x, y, length, drho, distanceSquared)
                                              : BasicPoint<T>{reference.unit.x, reference.unit.y};
  const Point& e0 = reference.unit;
  const T turn = angleNearZero(e0.x * e.y - e0.y * e.x, e0.x * e.x + e0.y * e.y);
  return {spanStretch(length, turn, reference.length, drho, uLeaving, uArriving),
          length,
          reference.direction + turn,
          e,
          -1.0,
          1.0,
          {-e.x, -e.y},
          e};
}

// Distance from point p to the segment [a, b].
inline double distanceToSegment(Point p, Point a, Point b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double lengthSquared = vx * vx + vy * vy;
  double t = lengthSquared > 0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / lengthSquared : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const double dx = p.x - (a.x + t * vx), dy = p.y - (a.y + t * vy);
  return std::sqrt(dx * dx + dy * dy);
}

// Whether the open segments [a, b] and [c, d] cross (touching ends do not count).
inline bool segmentsCross(Point a, Point b, Point c, Point d) {
  const auto side = [](Point p, Point q, Point r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const double d1 = side(c, d, a), d2 = side(c, d, b);
  const double d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace beltc::rt

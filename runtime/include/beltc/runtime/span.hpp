// Kelvin-Voigt belt spans (physics.md §2, paper eq. 6), their strain energy,
// and the hub load of a pulley.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <type_traits>

#include "beltc/runtime/geometry.hpp"

namespace beltc::rt {

struct SpanParameters {
  double tension;             // F_0, installation tension in the reference configuration, N
  double stiffness;           // EA, N per unit strain
  double damping;             // DA, N*s per unit strain rate
  double length;              // l_0, free length in the reference configuration, m
  double stiffnessPerLength;  // EA / l_0, N/m
  double dampingPerLength;    // DA / l_0, N*s/m
};

constexpr SpanParameters spanParameters(double tension, double stiffness, double damping,
                                        double length) {
  return {tension, stiffness, damping, length, stiffness / length, damping / length};
}

// Whether the span currently carries force. The switch between the two is an
// event (the unclamped tension crosses zero), so that the right-hand side is
// smooth within each mode.
enum class SpanMode : unsigned char { Taut, Slack };

// Eq. (6) without the max: the tension the span has while it is taut.
// (T: the state's scalar type, geometry.hpp.)
template <StateScalar T>
constexpr T spanTension(const SpanParameters& p, const T& stretch,
                        const std::type_identity_t<T>& stretchRate) {
  return p.tension + p.stiffnessPerLength * stretch + p.dampingPerLength * stretchRate;
}

// Eq. (6): a belt cannot push. In the slack mode the span carries nothing.
template <StateScalar T>
constexpr T spanForce(SpanMode mode, const T& tension) {
  return mode == SpanMode::Taut ? tension : T(0.0);
}

// The mode a tension implies (at a start, or in the static equilibrium).
constexpr SpanMode spanModeOf(double tension) {
  return tension >= 0 ? SpanMode::Taut : SpanMode::Slack;
}

// The event guard of a span: non-negative while its mode stays valid.
constexpr double spanGuard(SpanMode mode, double tension) {
  return mode == SpanMode::Taut ? tension : -tension;
}

// A located event toggles the mode.
constexpr SpanMode otherSpanMode(SpanMode mode) {
  return mode == SpanMode::Taut ? SpanMode::Slack : SpanMode::Taut;
}

// For run-time messages ("chattering at ...").
inline std::string spanGuardName(std::string_view span, SpanMode mode) {
  return "span " + std::string(span) + (mode == SpanMode::Taut ? " going slack" : " becoming taut");
}

// Strain energy of the elastic part, the integral of max(0, F_0 + EA x / l_0)
// over x from 0 to the stretch (physics.md §9).
constexpr double spanStrainEnergy(const SpanParameters& p, double stretch) {
  const double slackStretch = -p.tension * p.length / p.stiffness;  // where the force vanishes
  const double x = stretch > slackStretch ? stretch : slackStretch;
  return p.tension * x + 0.5 * p.stiffness * x * x / p.length;
}

// The power a span takes from the pulleys and does not store: its force times
// the stretch rate, less the rate of its strain energy (the elastic part
// max(0, F_0 + EA dl / l_0) times the stretch rate). While taut that is the
// damping's DA (dl/dt)^2 / l_0. With DA > 0 a span can also go slack while its
// elastic part is still in tension (fast enough retraction pulls eq. (6)
// below zero); the elastic energy it then gives up is lost as well, so that
// energy lost = integral of this power holds for the model at all times.
constexpr double spanDissipation(const SpanParameters& p, SpanMode mode, double stretch,
                                 double stretchRate) {
  const double elastic = p.tension + p.stiffnessPerLength * stretch;
  const double force = spanForce(mode, spanTension(p, stretch, stretchRate));
  return (force - (elastic > 0 ? elastic : 0.0)) * stretchRate;
}

// The belt's torque on a pulley's rotation by virtual work (physics.md §2):
// Q = -(F_leave d(stretch_leave)/du + F_arrive d(stretch_arrive)/du) * r, with
// u = r * rotation. On a fixed centre the partials are -1 and +1 (eq. 3), so
// Q = r (F_leave - F_arrive); the interpreter takes them from the general
// geometry (spanStretchPartials), the generated code folds them.
template <StateScalar T>
constexpr T beltTorque(double radius, const T& forceLeaving,
                       const std::type_identity_t<T>& partialLeaving,
                       const std::type_identity_t<T>& forceArriving,
                       const std::type_identity_t<T>& partialArriving) {
  return -(forceLeaving * partialLeaving + forceArriving * partialArriving) * radius;
}

// The equation of motion of a coordinate with inertia J (physics.md §1):
// J d2q/dt2 = Q - M_load.
template <StateScalar T>
constexpr T coordinateAcceleration(double inertia, const T& generalizedForce,
                                   const std::type_identity_t<T>& load) {
  return (generalizedForce - load) / inertia;
}

// What a span's force F presses on the pulleys at its ends, (F - m' v^2)+:
// the wrapped belt carries its own centrifugal tension m' v^2 (physics.md
// §2). The hub load and the belt's force on a moving centre (an arm) are
// made of it.
template <StateScalar T>
constexpr T hubShare(const T& force, double centrifugalTension) {
  return force > centrifugalTension ? force - centrifugalTension : T(0.0);
}

// The energy of the centrifugal tension T_c = m' v^2 in a span of stretch
// dl, -T_c dl: summed over the spans, the potential of its share in the
// arms' equations (the rotations' share cancels around the loop), exact
// while every span at an arm carries more than T_c.
constexpr double centrifugalEnergy(double centrifugalTension, double stretch) {
  return -centrifugalTension * stretch;
}

// Hub load of a pulley: the vector sum of the two span forces along their
// directions (the arriving span pulls back along its direction of travel, the
// leaving one forward along its own), each less the centrifugal part m' v^2
// that the wrapped belt carries itself (physics.md §2). The directions are
// unit vectors of belt travel. Returns the magnitude.
inline Point hubForce(double forceArriving, double arrivingX, double arrivingY, double forceLeaving,
                      double leavingX, double leavingY, double centrifugalTension) {
  const double a = hubShare(forceArriving, centrifugalTension);
  const double l = hubShare(forceLeaving, centrifugalTension);
  return {l * leavingX - a * arrivingX, l * leavingY - a * arrivingY};
}

inline double hubLoad(double forceArriving, double arrivingX, double arrivingY, double forceLeaving,
                      double leavingX, double leavingY, double centrifugalTension) {
  const Point f = hubForce(forceArriving, arrivingX, arrivingY, forceLeaving, leavingX, leavingY,
                           centrifugalTension);
  return std::sqrt(f.x * f.x + f.y * f.y);
}

// Its direction, rad counter-clockwise from +x, taken within half a turn of
// `reference` (the direction in the nominal layout), so that a hub load
// whose direction swings about +-180 deg keeps a continuous angle.
inline double hubLoadDirection(double forceArriving, double arrivingX, double arrivingY,
                               double forceLeaving, double leavingX, double leavingY,
                               double centrifugalTension, double reference) {
  const Point f = hubForce(forceArriving, arrivingX, arrivingY, forceLeaving, leavingX, leavingY,
                           centrifugalTension);
  const double angle = std::atan2(f.y, f.x);
  return reference + std::remainder(angle - reference, 2 * std::numbers::pi);
}

// ------------------------------------------------- the capstan law, eq. (13)
// A pulley's belt sticks while F_t - m'v^2 <= (F_s - m'v^2) e^{mu beta}
// (physics.md §6), F_t and F_s the larger and the smaller of its spans'
// forces: the tension ratio it needs (infinite where the slack side carries
// no more than m'v^2), the capstan limit, and the effective tension F_t - F_s
// the law lets it pass with its slack side as it is.
inline double tensionRatioNeeded(double tight, double slack, double centrifugalTension) {
  return slack > centrifugalTension
             ? hubShare(tight, centrifugalTension) / hubShare(slack, centrifugalTension)
             : std::numeric_limits<double>::infinity();
}
template <StateScalar T>
T capstanLimit(double friction, const T& wrap) {
  using std::exp;
  return exp(friction * wrap);
}
inline double passableEffectiveTension(double slack, double centrifugalTension,
                                       double capstanLimit) {
  return hubShare(slack, centrifugalTension) * (capstanLimit - 1);
}
// The slip margin: the capstan limit over the tension ratio the pulley needs
// (1: it is about to slip; 0 where its slack side carries no more than
// m'v^2), from its two spans' forces.
inline double slipMargin(double forceArriving, double forceLeaving, double centrifugalTension,
                         double friction, double wrap) {
  const double tight = forceArriving > forceLeaving ? forceArriving : forceLeaving;
  const double slack = forceArriving > forceLeaving ? forceLeaving : forceArriving;
  return capstanLimit(friction, wrap) / tensionRatioNeeded(tight, slack, centrifugalTension);
}

// A pulley's current wrap beta: the turn from the arriving span's unit
// vector of travel to the leaving one's, in the pulley's sense of rotation
// (+1 counter-clockwise), taken within half a turn of its wrap in the
// nominal layout (so that it stays continuous where it is near 0 or a whole
// turn). Moving arms change it.
template <StateScalar T>
T currentWrap(const T& arrivingX, const std::type_identity_t<T>& arrivingY,
              const std::type_identity_t<T>& leavingX, const std::type_identity_t<T>& leavingY,
              int sense, double nominalWrap) {
  using std::atan2, std::remainder;
  const T turn = atan2(arrivingX * leavingY - arrivingY * leavingX,
                       arrivingX * leavingX + arrivingY * leavingY);
  return nominalWrap + remainder(sense * turn - nominalWrap, 2 * std::numbers::pi);
}

}  // namespace beltc::rt

// Rotational couplings between two bodies (physics.md §5, docs/model.md): a
// spring-damper (a decoupler's spring, a damper's rubber), optionally with a
// Coulomb friction that sticks and slips, and a one-way clutch (an
// overrunning alternator pulley). Each acts between a driving body a and a
// driven body b; the relative rotation is that of a against b, deviations
// from the nominal rotation both share: dtheta = theta_a - theta_b,
// domega = omega_a - omega_b. The torque it gives is the torque on b in its
// sense of rotation; a gets its opposite.
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>

#include "beltc/runtime/scalar.hpp"

namespace beltc::rt {

// ------------------------------------------------------ spring-damper

struct SpringCoupling {
  double preload;   // N*m at zero relative rotation (the assembled wind-up)
  double rate;      // N*m/rad
  double damping;   // N*m*s/rad
  double friction;  // M_f, N*m: a Coulomb term beside the spring (0: none)
};

// With friction: sliding forward (domega > 0, the friction drives the
// driven body on), sliding back (domega < 0), or stuck (domega = 0, the
// friction passing what keeps the bodies together, within [-M_f, M_f]).
enum class CouplingMode : unsigned char { Stuck, SlidingForward, SlidingBack };

// M = M0 + k dtheta + d domega.
// (T: the state's scalar type, geometry.hpp.)
template <StateScalar T>
constexpr T springCouplingTorque(const SpringCoupling& s, const T& relativeAngle,
                                 const std::type_identity_t<T>& relativeRate) {
  return s.preload + s.rate * relativeAngle + s.damping * relativeRate;
}

// Sliding, M0 + k dtheta + d domega +- M_f. (Stuck: the torque that keeps
// the bodies together, clutchHeldTorque, and no friction in the static
// equilibrium, as on the tensioners' arms.)
template <StateScalar T>
constexpr T frictionCouplingTorque(const SpringCoupling& s, CouplingMode mode,
                                   const T& relativeAngle,
                                   const std::type_identity_t<T>& relativeRate) {
  return springCouplingTorque(s, relativeAngle, relativeRate) +
         (mode == CouplingMode::SlidingForward ? s.friction
          : mode == CouplingMode::SlidingBack  ? -s.friction
                                               : 0.0);
}

constexpr bool couplingStuck(CouplingMode mode) {
  return mode == CouplingMode::Stuck;
}

// >= 0 while the mode holds. Sliding: guard 0, the relative rate in its
// sense (guard 1 inactive). Stuck: the friction's share F = M - (M0 + k
// dtheta) of the torque M that keeps the bodies together within the
// friction, M_f - F (guard 0) and M_f + F (guard 1).
constexpr double couplingGuard(const SpringCoupling& s, CouplingMode mode, int k,
                               double relativeAngle, double relativeRate, double torque) {
  if (mode == CouplingMode::SlidingForward) return k == 0 ? relativeRate : 1.0;
  if (mode == CouplingMode::SlidingBack) return k == 0 ? -relativeRate : 1.0;
  const double f = torque - (s.preload + s.rate * relativeAngle);
  return k == 0 ? s.friction - f : s.friction + f;
}

inline std::string couplingGuardName(std::string_view coupling, CouplingMode mode, int k) {
  const std::string name = "coupling " + std::string(coupling);
  if (mode != CouplingMode::Stuck) return name + " coming to rest";
  return name + (k == 0 ? " slipping forward" : " slipping back");
}

// The mode after guard k fired, `held` the torque that would keep the bodies
// together now: stuck, it slips the way the friction no longer holds;
// sliding, it came to rest and sticks if the friction can hold it, or slides
// on the way the rest of the torque drives it.
constexpr CouplingMode couplingModeAfterSwitch(const SpringCoupling& s, CouplingMode mode, int k,
                                               double relativeAngle, double held) {
  if (mode == CouplingMode::Stuck)
    return k == 0 ? CouplingMode::SlidingForward : CouplingMode::SlidingBack;
  const double f = held - (s.preload + s.rate * relativeAngle);
  return f > s.friction    ? CouplingMode::SlidingForward
         : f < -s.friction ? CouplingMode::SlidingBack
                           : CouplingMode::Stuck;
}

// The mode from the state at a start: sliding the way the bodies move
// against each other, or (at rest) as after coming to rest.
constexpr CouplingMode couplingModeOf(const SpringCoupling& s, double relativeAngle,
                                      double relativeRate, double held) {
  return relativeRate > 0 ? CouplingMode::SlidingForward
         : relativeRate < 0
             ? CouplingMode::SlidingBack
             : couplingModeAfterSwitch(s, CouplingMode::SlidingForward, 0, relativeAngle, held);
}

// 1 while stuck (the `stuck` output).
constexpr double stuckIndicator(CouplingMode mode) {
  return mode == CouplingMode::Stuck ? 1.0 : 0.0;
}

// What the friction takes while sliding, its torque times domega (M_f
// |domega| but where domega has not yet the sense of the mode, within an
// event's location or as a slide begins from domega = 0).
constexpr double couplingFrictionDissipation(const SpringCoupling& s, CouplingMode mode,
                                             double relativeRate) {
  return mode == CouplingMode::SlidingForward ? s.friction * relativeRate
         : mode == CouplingMode::SlidingBack  ? -s.friction * relativeRate
                                              : 0.0;
}

// The energy of the spring, M0 dtheta + k dtheta^2 / 2, and the power its
// damper takes, d domega^2.
constexpr double springCouplingEnergy(const SpringCoupling& s, double relativeAngle) {
  return (s.preload + 0.5 * s.rate * relativeAngle) * relativeAngle;
}
constexpr double springCouplingDissipation(const SpringCoupling& s, double relativeRate) {
  return s.damping * relativeRate * relativeRate;
}

// ------------------------------------------------------ one-way clutch

// Engaged: the driven side lags, the clutch winds up by psi >= 0 and passes
// M = c psi^e. Free: it overruns (domega < 0), the races sliding against the
// Coulomb drag. Held: the races at rest against each other (domega = 0,
// psi = 0), held by the Coulomb drag, which passes the torque that keeps
// the two bodies together while that lies within [-M_c, 0].
enum class ClutchMode : unsigned char { Free, Engaged, Held };

struct ClutchParameters {
  double stiffness;    // c, N*m/rad^e
  double exponent;     // e
  double dragViscous;  // N*m*s/rad, always
  double dragCoulomb;  // M_c, N*m, while the races slide or are held
};

// The wind-up: the relative rotation since the clutch engaged (`offset`:
// the relative rotation then).
template <StateScalar T>
constexpr T clutchWindUp(const T& relativeAngle, double offset) {
  return relativeAngle - offset;
}

// The engaged stiffness's torque, c |psi|^e with the sign of psi: psi < 0
// only within an event's location (and in the static equilibrium's Newton
// iterates), where the odd extension keeps the torque smooth.
// |psi|^e: e = 1.5, the usual clutch law, as |psi| sqrt|psi| (a third of
// std::pow's time).
// (With T = Dual: pow, whose derivative e |psi|^(e-1) is finite at psi = 0.)
template <StateScalar T>
T clutchPower(const T& psi, double exponent) {
  using std::abs, std::pow;
  const T a = abs(psi);
  if constexpr (std::is_same_v<T, double>)
    return exponent == 1.5 ? a * std::sqrt(a) : std::pow(a, exponent);
  else
    return pow(a, exponent);
}

template <StateScalar T>
T clutchSpringTorque(const ClutchParameters& c, const T& windUp) {
  const T m = c.stiffness * clutchPower(windUp, c.exponent);
  return windUp < 0 ? -m : m;
}

// The engaged stiffness's slope where it passes `torque` (> 0):
// d(c psi^e)/d psi = e c psi^(e-1) at psi = (torque / c)^(1/e).
inline double clutchStiffnessAt(const ClutchParameters& c, double torque) {
  const double windUp = std::pow(torque / c.stiffness, 1 / c.exponent);
  return c.exponent * c.stiffness * std::pow(windUp, c.exponent - 1);
}

// The torque on the driven side, engaged or free: the engaged stiffness, a
// viscous drag that always acts, and while the races slide (free: domega <
// 0) the Coulomb drag against the sliding. Engaged, the races move together
// up to the wind-up's elasticity and the Coulomb drag does not act. (Held:
// the torque that holds the bodies together, clutchHeldTorque.)
template <StateScalar T>
T clutchTorque(const ClutchParameters& c, ClutchMode mode, const T& windUp,
               const std::type_identity_t<T>& relativeRate) {
  const T drag = c.dragViscous * relativeRate;
  if (mode == ClutchMode::Engaged) return clutchSpringTorque(c, windUp) + drag;
  // Free: the driven side runs ahead (from domega = 0 as it breaks loose).
  return drag - c.dragCoulomb;
}

constexpr bool clutchHeld(ClutchMode mode) {
  return mode == ClutchMode::Held;
}

// The torque M on the driven body b (and -M on the driving body a) that
// gives both the same acceleration, T_a and T_b the other torques on them:
// (T_a - M) / J_a = (T_b + M) / J_b.
template <StateScalar T>
constexpr T clutchHeldTorque(double drivingInertia, const T& drivingTorque, double drivenInertia,
                             const std::type_identity_t<T>& drivenTorque) {
  return (drivenInertia * drivingTorque - drivingInertia * drivenTorque) /
         (drivingInertia + drivenInertia);
}
// The same for a prescribed driving body of acceleration alpha (the crank).
template <StateScalar T>
constexpr T clutchHeldTorqueByPrescribed(const T& alpha, double drivenInertia,
                                         const std::type_identity_t<T>& drivenTorque) {
  return drivenInertia * alpha - drivenTorque;
}

// >= 0 while the mode holds. Guard 0: engaged, the wind-up; free, the driven
// side's lead (omega_b - omega_a); held, the torque the drag would have to
// pass the other way (-M: it engages once the driving side pushes). Guard 1
// (held only): the holding torque within the drag, M + M_c.
constexpr double clutchGuard(ClutchMode mode, double windUp, double relativeRate, double torque) {
  return mode == ClutchMode::Engaged ? windUp : mode == ClutchMode::Free ? -relativeRate : -torque;
}
constexpr double clutchOverrunGuard(const ClutchParameters& c, ClutchMode mode, double torque) {
  return mode == ClutchMode::Held ? torque + c.dragCoulomb : 1.0;
}

inline std::string clutchGuardName(std::string_view clutch, ClutchMode mode, int k) {
  const std::string name = "clutch " + std::string(clutch);
  if (mode == ClutchMode::Engaged) return name + " free-wheeling";
  if (mode == ClutchMode::Free) return name + " catching up";
  return name + (k == 0 ? " engaging" : " breaking loose");
}

// The mode after guard k fired, `held` the torque that would hold the bodies
// together now. Engaged, the wind-up is spent: it free-wheels. Free, the
// speeds met: it engages if the driving side would push the driven one
// (held > 0), is held by the drag if that suffices (-M_c <= held <= 0, with
// a Coulomb drag), and free-wheels on otherwise. Held: it engages (guard 0)
// or breaks loose (guard 1).
constexpr ClutchMode clutchModeAfterSwitch(const ClutchParameters& c, ClutchMode mode, int k,
                                           double held) {
  switch (mode) {
    case ClutchMode::Engaged:
      return ClutchMode::Free;
    case ClutchMode::Free:
      return held > 0                                      ? ClutchMode::Engaged
             : c.dragCoulomb > 0 && held >= -c.dragCoulomb ? ClutchMode::Held
                                                           : ClutchMode::Free;
    case ClutchMode::Held:
      return k == 0 ? ClutchMode::Engaged : ClutchMode::Free;
  }
  return mode;
}

// The offset after a switch: engaging, the relative rotation now (psi starts
// at 0); otherwise unchanged (psi is not used).
constexpr double clutchOffsetAfterSwitch(ClutchMode mode, double relativeAngle, double offset) {
  return mode == ClutchMode::Engaged ? relativeAngle : offset;
}

// The driven body's rate at a switch, from the mode before it: where the
// speeds met (free: it caught up; held: it engages or breaks loose), the
// driving body's exactly, so that the next mode starts from domega = 0 (not
// from the event location's 1e-12, whose sign would decide at once);
// engaged (the wind-up spent, the speeds apart), its own.
constexpr double clutchDrivenRateAfterSwitch(ClutchMode before, double drivingRate,
                                             double drivenRate) {
  return before == ClutchMode::Engaged ? drivenRate : drivingRate;
}

// The mode from the state at a start (offset 0: the static equilibrium's
// wind-up): engaged while wound up, or at psi = 0 with the driving side
// faster.
constexpr ClutchMode clutchModeOf(double windUp, double relativeRate) {
  return windUp > 0 || (windUp == 0 && relativeRate > 0) ? ClutchMode::Engaged : ClutchMode::Free;
}

// 1 while engaged (the `engaged` output).
constexpr double engagedIndicator(ClutchMode mode) {
  return mode == ClutchMode::Engaged ? 1.0 : 0.0;
}

// The wind-up while engaged, 0 otherwise (the `windup` output).
constexpr double engagedWindUp(ClutchMode mode, double windUp) {
  return mode == ClutchMode::Engaged ? windUp : 0.0;
}

// The energy in the engaged stiffness, c |psi|^(e+1) / (e+1), and the power
// the drag takes, its torque times domega (nothing while held: the races do
// not move).
inline double clutchEnergy(const ClutchParameters& c, ClutchMode mode, double windUp) {
  if (mode != ClutchMode::Engaged) return 0.0;
  return c.stiffness * clutchPower(windUp, c.exponent) * std::abs(windUp) / (c.exponent + 1);
}
inline double clutchDissipation(const ClutchParameters& c, ClutchMode mode, double relativeRate) {
  const double viscous = c.dragViscous * relativeRate * relativeRate;
  return mode == ClutchMode::Free      ? viscous - c.dragCoulomb * relativeRate
         : mode == ClutchMode::Engaged ? viscous
                                       : 0.0;
}

}  // namespace beltc::rt

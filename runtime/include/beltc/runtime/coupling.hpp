// Rotational couplings between two bodies (physics.md §5): a spring-damper
// (a decoupler's spring, a damper's rubber) and a one-way clutch (an
// overrunning alternator pulley). Each acts between a driving body a and a
// driven body b; the relative rotation is that of a against b, deviations
// from the nominal rotation both share: dtheta = theta_a - theta_b,
// domega = omega_a - omega_b. The torque it gives is the torque on b in its
// sense of rotation; a gets its opposite.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

namespace beltc::rt {

// ------------------------------------------------------ spring-damper

struct SpringCoupling {
  double preload;  // N*m at zero relative rotation (the assembled wind-up)
  double rate;     // N*m/rad
  double damping;  // N*m*s/rad
};

// M = M0 + k dtheta + d domega.
constexpr double springCouplingTorque(const SpringCoupling& s, double relativeAngle,
                                      double relativeRate) {
  return s.preload + s.rate * relativeAngle + s.damping * relativeRate;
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
constexpr double clutchWindUp(double relativeAngle, double offset) {
  return relativeAngle - offset;
}

// The engaged stiffness's torque, c |psi|^e with the sign of psi: psi < 0
// only within an event's location (and in the static equilibrium's Newton
// iterates), where the odd extension keeps the torque smooth.
// |psi|^e: e = 1.5, the usual clutch law, as |psi| sqrt|psi| (a third of
// std::pow's time).
inline double clutchPower(double psi, double exponent) {
  const double a = std::abs(psi);
  return exponent == 1.5 ? a * std::sqrt(a) : std::pow(a, exponent);
}

inline double clutchSpringTorque(const ClutchParameters& c, double windUp) {
  const double m = c.stiffness * clutchPower(windUp, c.exponent);
  return windUp < 0 ? -m : m;
}

// The torque on the driven side, engaged or free: the engaged stiffness, a
// viscous drag that always acts, and while the races slide (free: domega <
// 0) the Coulomb drag against the sliding. Engaged, the races move together
// up to the wind-up's elasticity and the Coulomb drag does not act. (Held:
// the torque that holds the bodies together, clutchHeldTorque.)
inline double clutchTorque(const ClutchParameters& c, ClutchMode mode, double windUp,
                           double relativeRate) {
  const double drag = c.dragViscous * relativeRate;
  if (mode == ClutchMode::Engaged) return clutchSpringTorque(c, windUp) + drag;
  const double coulomb = relativeRate < 0 ? -c.dragCoulomb : relativeRate > 0 ? c.dragCoulomb : 0;
  return drag + coulomb;
}

constexpr bool clutchHeld(ClutchMode mode) {
  return mode == ClutchMode::Held;
}

// The torque M on the driven body b (and -M on the driving body a) that
// gives both the same acceleration, T_a and T_b the other torques on them:
// (T_a - M) / J_a = (T_b + M) / J_b.
constexpr double clutchHeldTorque(double drivingInertia, double drivingTorque, double drivenInertia,
                                  double drivenTorque) {
  return (drivenInertia * drivingTorque - drivingInertia * drivenTorque) /
         (drivingInertia + drivenInertia);
}
// The same for a prescribed driving body of acceleration alpha (the crank).
constexpr double clutchHeldTorqueByPrescribed(double alpha, double drivenInertia,
                                              double drivenTorque) {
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

// The driven body's rate after a switch: held, the driving body's (the
// speeds met to within the event's location; the constraint then keeps
// them equal).
constexpr double clutchDrivenRateAfterSwitch(ClutchMode mode, double drivingRate,
                                             double drivenRate) {
  return mode == ClutchMode::Held ? drivingRate : drivenRate;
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
// the drag takes (nothing while held: the races do not move).
inline double clutchEnergy(const ClutchParameters& c, ClutchMode mode, double windUp) {
  if (mode != ClutchMode::Engaged) return 0.0;
  return c.stiffness * clutchPower(windUp, c.exponent) * std::abs(windUp) / (c.exponent + 1);
}
inline double clutchDissipation(const ClutchParameters& c, ClutchMode mode, double relativeRate) {
  const double viscous = c.dragViscous * relativeRate * relativeRate;
  return mode == ClutchMode::Free      ? viscous + c.dragCoulomb * std::abs(relativeRate)
         : mode == ClutchMode::Engaged ? viscous
                                       : 0.0;
}

}  // namespace beltc::rt

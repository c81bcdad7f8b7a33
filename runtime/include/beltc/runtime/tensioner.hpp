// Tensioners (physics.md §3, §4; paper §2.5-2.6): a lever turning about a
// fixed pivot carries a pulley. The mechanical tensioner adds a torsion
// spring, Coulomb friction that can lock the arm, and end stops; the
// hydraulic one a strut with a preloaded spring and a damper behind a check
// valve. Angles are absolute and counter-clockwise positive.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/geometry.hpp"

namespace beltc::rt {

// ---------------------------------------------------------------- kinematics

// Where the arm puts its pulley, and how fast that point moves per radian.
// (T: the state's scalar type, geometry.hpp.)
template <class T>
struct BasicArmPosition {
  BasicPoint<T> center;
  BasicPoint<T> perAngle;  // d center / d angle
};
using ArmPosition = BasicArmPosition<double>;

// The arm along direction a = (cos, sin) from the pivot.
template <StateScalar T>
BasicArmPosition<T> armPosition(Point pivot, double length, BasicDirection<T> a) {
  return {{pivot.x + length * a.cos, pivot.y + length * a.sin}, {-length * a.sin, length * a.cos}};
}

inline ArmPosition armPosition(Point pivot, double length, double angle) {
  return armPosition(pivot, length, direction(angle));
}

// The strut from the point at `attachment` along the arm to a fixed anchor:
// its length x and dx / d angle (the lever's nonlinear kinematics).
template <class T>
struct BasicStrutGeometry {
  T length;
  T lengthPerAngle;
};
using StrutGeometry = BasicStrutGeometry<double>;

template <StateScalar T>
BasicStrutGeometry<T> strutGeometry(Point pivot, double attachment, BasicDirection<T> arm,
                                    Point anchor) {
  using std::sqrt;
  const BasicArmPosition<T> p = armPosition(pivot, attachment, arm);
  const T dx = p.center.x - anchor.x, dy = p.center.y - anchor.y;
  const T length = sqrt(dx * dx + dy * dy);
  return {length, (dx * p.perAngle.x + dy * p.perAngle.y) / length};
}

inline StrutGeometry strutGeometry(Point pivot, double attachment, double angle, Point anchor) {
  return strutGeometry(pivot, attachment, direction(angle), anchor);
}

// The belt's torque on an arm by virtual work: -F d(stretch)/d(angle) for each
// of the two spans at its pulley, through the pulley centre's motion.
template <StateScalar T>
constexpr T armBeltTorque(const BasicPoint<T>& perAngle, const std::type_identity_t<T>& forceLeaving,
                          const BasicPoint<std::type_identity_t<T>>& leavingByCenter,
                          const std::type_identity_t<T>& forceArriving,
                          const BasicPoint<std::type_identity_t<T>>& arrivingByCenter) {
  return -(forceLeaving * (leavingByCenter.x * perAngle.x + leavingByCenter.y * perAngle.y) +
           forceArriving * (arrivingByCenter.x * perAngle.x + arrivingByCenter.y * perAngle.y));
}

// ------------------------------------------------------- torsion spring

// The spring's torque, pushing the pulley into the belt: M_0 at the nominal
// angle, less the rate times the turn beyond it (physics.md §3). `intoBelt`
// is +1 when a counter-clockwise turn presses the pulley into the belt.
template <StateScalar T>
constexpr T springTorque(double torqueAtNominal, double rate, int intoBelt, const T& angle,
                         double nominalAngle) {
  return intoBelt * torqueAtNominal - rate * (angle - nominalAngle);
}

// Its potential energy, zero at the nominal angle.
constexpr double springEnergy(double torqueAtNominal, double rate, int intoBelt, double angle,
                              double nominalAngle) {
  const double turn = angle - nominalAngle;
  return -intoBelt * torqueAtNominal * turn + 0.5 * rate * turn * turn;
}

// ------------------------------------------------------------- end stops

// Free, or pressed against the lower or the upper stop: a stiff contact whose
// damping grows with the penetration (Hunt and Crossley), so that the torque
// rises from zero at first contact and never pulls the arm back on release.
// Entering and leaving the contact are events.
enum class StopMode : unsigned char { Free, AtMin, AtMax };

struct StopParameters {
  double min, max;   // rad
  double stiffness;  // N*m/rad
  double damping;    // N*m*s/rad^2: torque per rad of penetration per rad/s
};

// Penetration into the stop of a mode and its rate (zero while free).
template <class T>
struct BasicStopPenetration {
  T depth, rate;
};
using StopPenetration = BasicStopPenetration<double>;
template <StateScalar T>
constexpr BasicStopPenetration<T> stopPenetration(const StopParameters& p, StopMode mode,
                                                  const T& angle,
                                                  const std::type_identity_t<T>& rate) {
  switch (mode) {
    case StopMode::Free:
      return {T(0.0), T(0.0)};
    case StopMode::AtMin:
      return {p.min - angle, -rate};
    case StopMode::AtMax:
      return {angle - p.max, rate};
  }
  return {T(0.0), T(0.0)};
}

// The magnitude of the contact torque, k d + c d dd/dt, never negative.
template <StateScalar T>
constexpr T stopContact(const StopParameters& p, const BasicStopPenetration<T>& d) {
  const T torque = p.stiffness * d.depth + p.damping * d.depth * d.rate;
  return torque > 0 ? torque : T(0.0);
}

template <StateScalar T>
constexpr T stopTorque(const StopParameters& p, StopMode mode, const T& angle,
                       const std::type_identity_t<T>& rate) {
  const T contact = stopContact(p, stopPenetration(p, mode, angle, rate));
  return mode == StopMode::AtMin ? contact : -contact;
}

constexpr double stopEnergy(const StopParameters& p, StopMode mode, double angle) {
  const double depth = stopPenetration<double>(p, mode, angle, 0.0).depth;
  return 0.5 * p.stiffness * depth * depth;
}

// Guard k (0: the lower stop, 1: the upper) of a mode: >= 0 while it holds.
constexpr double stopGuard(const StopParameters& p, StopMode mode, int k, double angle) {
  if (mode == StopMode::Free) return k == 0 ? angle - p.min : p.max - angle;
  if (mode == StopMode::AtMin) return k == 0 ? p.min - angle : 1.0;
  return k == 1 ? angle - p.max : 1.0;
}

constexpr StopMode stopModeOf(const StopParameters& p, double angle) {
  return angle < p.min ? StopMode::AtMin : angle > p.max ? StopMode::AtMax : StopMode::Free;
}

constexpr StopMode switchStop(StopMode mode, int k) {
  if (mode != StopMode::Free) return StopMode::Free;
  return k == 0 ? StopMode::AtMin : StopMode::AtMax;
}

// Power the stop takes and does not store: its contact torque times the
// penetration rate, less the rate of its elastic energy.
constexpr double stopDissipation(const StopParameters& p, StopMode mode, double angle,
                                 double rate) {
  const StopPenetration d = stopPenetration<double>(p, mode, angle, rate);
  return (stopContact(p, d) - p.stiffness * d.depth) * d.rate;
}

inline std::string stopGuardName(std::string_view tensioner, StopMode mode, int k) {
  const std::string which = k == 0 ? "lower" : "upper";
  return "tensioner " + std::string(tensioner) +
         (mode == StopMode::Free ? " reaching its " : " leaving its ") + which + " stop";
}

// ------------------------------------------------------ Coulomb friction

// Stick-slip of a friction arm (physics.md §3): stuck (the coordinate is
// frozen and the friction balances the other torques), or sliding into or out
// of the belt against a friction torque that may differ between the two
// directions (asymmetric-damping tensioners). Both transitions are events.
enum class ArmMode : unsigned char { Stuck, SlidingIn, SlidingOut };

struct Friction {
  double loading;    // N*m, while the arm moves out of the belt (the spring is being wound up)
  double unloading;  // N*m, while it moves into the belt
};

// The friction torque (counter-clockwise positive) while sliding; stuck, it
// is whatever balances `otherTorque`.
template <StateScalar T>
constexpr T frictionTorque(const Friction& f, ArmMode mode, int intoBelt, const T& otherTorque) {
  switch (mode) {
    case ArmMode::SlidingIn:
      return T(-intoBelt * f.unloading);
    case ArmMode::SlidingOut:
      return T(intoBelt * f.loading);
    case ArmMode::Stuck:
      return -otherTorque;
  }
  return T(0.0);
}

// Guard k (0 or 1) of a mode, >= 0 while it holds. Sliding: the rate keeps
// its sign (guard 1 unused). Stuck: the other torques stay within the
// friction limit into the belt (guard 0) and out of it (guard 1).
constexpr double frictionGuard(const Friction& f, ArmMode mode, int k, int intoBelt, double rate,
                               double otherTorque) {
  switch (mode) {
    case ArmMode::SlidingIn:
      return k == 0 ? intoBelt * rate : 1.0;
    case ArmMode::SlidingOut:
      return k == 0 ? -intoBelt * rate : 1.0;
    case ArmMode::Stuck:
      return k == 0 ? f.unloading - intoBelt * otherTorque : f.loading + intoBelt * otherTorque;
  }
  return 1.0;
}

// The mode for an arm at rest (a start, or the end of a sliding phase): stuck
// if the friction can hold the other torques, else sliding where they push.
constexpr ArmMode modeAtRest(const Friction& f, int intoBelt, double otherTorque) {
  const double pushIn = intoBelt * otherTorque;
  if (pushIn > f.unloading) return ArmMode::SlidingIn;
  if (pushIn < -f.loading) return ArmMode::SlidingOut;
  return ArmMode::Stuck;
}

constexpr ArmMode modeOfRate(const Friction& f, int intoBelt, double rate, double otherTorque) {
  if (rate * intoBelt > 0) return ArmMode::SlidingIn;
  if (rate * intoBelt < 0) return ArmMode::SlidingOut;
  return modeAtRest(f, intoBelt, otherTorque);
}

// The switch when friction guard k fires: a stuck arm breaks loose (into the
// belt for k = 0, out of it for k = 1); a sliding one came to rest, its rate
// set to zero, and sticks (armModeAtRest, after all switches, decides
// whether friction can hold it there).
constexpr ArmMode frictionModeAfterSwitch(ArmMode mode, int k) {
  if (mode != ArmMode::Stuck) return ArmMode::Stuck;
  return k == 0 ? ArmMode::SlidingIn : ArmMode::SlidingOut;
}
constexpr double frictionRateAfterSwitch(ArmMode mode, double rate) {
  return mode == ArmMode::Stuck ? rate : 0.0;
}

// An arm that came to rest sticks only if friction can hold it.
constexpr ArmMode armModeAtRest(ArmMode mode, double rate, const Friction& f, int intoBelt,
                                double otherTorque) {
  return mode == ArmMode::Stuck && rate == 0.0 ? modeAtRest(f, intoBelt, otherTorque) : mode;
}

// 1 while friction holds the arm (the `locked` output).
constexpr double lockedIndicator(ArmMode mode) {
  return mode == ArmMode::Stuck ? 1.0 : 0.0;
}

inline std::string frictionGuardName(std::string_view tensioner, ArmMode mode, int k) {
  if (mode != ArmMode::Stuck) return "tensioner " + std::string(tensioner) + " coming to rest";
  return "tensioner " + std::string(tensioner) + " breaking loose " +
         (k == 0 ? "into the belt" : "out of the belt");
}

// Power lost to friction while sliding.
constexpr double frictionDissipation(const Friction& f, ArmMode mode, double rate) {
  return mode == ArmMode::SlidingIn    ? f.unloading * (rate < 0 ? -rate : rate)
         : mode == ArmMode::SlidingOut ? f.loading * (rate < 0 ? -rate : rate)
                                       : 0.0;
}

// ------------------------------------------------------- hydraulic strut

// The check valve (physics.md §4): closed while the strut is pressed together
// (the damper force builds up through the series stiffness), open while it
// extends (no hydraulic force).
enum class ValveMode : unsigned char { Open, Closed };

struct StrutParameters {
  double preload;        // N at the nominal length, pushing apart
  double rate;           // N/m
  double nominalLength;  // m
  double oilStiffness;   // c, N/m
  double oilDamping;     // d, N*s/m
};

// The spring part of the strut force (pushing the strut apart).
template <StateScalar T>
constexpr T strutSpringForce(const StrutParameters& p, const T& length) {
  return p.preload + p.rate * (p.nominalLength - length);
}

constexpr double strutSpringEnergy(const StrutParameters& p, double length) {
  const double extension = length - p.nominalLength;
  return -p.preload * extension + 0.5 * p.rate * extension * extension;
}

// The rate of the hydraulic force F_h, eqs (11)-(12): a damper d in series
// with a stiffness c, contracted at -dx/dt: dF_h/dt = c (-dx/dt - F_h / d).
template <StateScalar T>
constexpr T hydraulicForceRate(const StrutParameters& p, ValveMode mode, const T& force,
                               const std::type_identity_t<T>& lengthRate) {
  return mode == ValveMode::Closed ? p.oilStiffness * (-lengthRate - force / p.oilDamping)
                                   : T(0.0);
}

// The contraction speed at which the open valve's ball seats, m/s: a valve
// needs a reverse flow to close. Without it a strut at rest (a drive
// without excitation) sits where the valve opens and closes, and its
// integration noise of 1e-12 m/s chatters it shut and open at every step.
// In a dynamic run it closes later by v_c / a at the strut's acceleration a
// (3e-7 s at the 3 m/s^2 of the hydraulic reference drive at idle), the
// strut moving by v_c^2 / (2 a) meanwhile (2e-13 m).
inline constexpr double kValveClosingSpeed = 1e-6;

// Closed: the force stays non-negative; open: the strut keeps extending, or
// contracts slower than the closing speed.
constexpr double valveGuard(ValveMode mode, double force, double lengthRate) {
  return mode == ValveMode::Closed ? force : lengthRate + kValveClosingSpeed;
}

constexpr ValveMode valveModeOf(double force, double lengthRate) {
  return force > 0 || lengthRate < -kValveClosingSpeed ? ValveMode::Closed : ValveMode::Open;
}

// At the event: the valve opens when the hydraulic force has fallen to zero
// (it is then held at zero), and closes when the strut starts to contract.
constexpr ValveMode switchValve(ValveMode mode) {
  return mode == ValveMode::Closed ? ValveMode::Open : ValveMode::Closed;
}

// The damper force after the valve switched: an open valve discharges it.
constexpr double damperForceAfterSwitch(ValveMode mode, double force) {
  return mode == ValveMode::Open ? 0.0 : force;
}

inline std::string valveGuardName(std::string_view tensioner, ValveMode mode) {
  return "tensioner " + std::string(tensioner) + " check valve " +
         (mode == ValveMode::Closed ? "opening" : "closing");
}

// Energy in the series stiffness, and the power the damper dissipates.
constexpr double hydraulicEnergy(const StrutParameters& p, ValveMode mode, double force) {
  return mode == ValveMode::Closed ? 0.5 * force * force / p.oilStiffness : 0.0;
}
constexpr double hydraulicDissipation(const StrutParameters& p, ValveMode mode, double force) {
  return mode == ValveMode::Closed ? force * force / p.oilDamping : 0.0;
}

// A tensioner's parameters as the kernels take them (SI; angles in rad,
// counter-clockwise).
struct TensionerParameters {
  std::string name;
  bool hydraulic = false;
  Point pivot;
  double armLength = 0, nominalAngle = 0;
  Direction nominalDirection;  // (cos, sin) of nominalAngle
  double inertia = 0;  // arm and pulley about the pivot
  int intoBelt = 1;    // the sense of rotation that presses the pulley into the belt
  double springTorque = 0, springRate = 0;
  Friction friction{0, 0};
  bool hasStops = false;
  StopParameters stops{0, 0, 0, 0};
  double strutAttachment = 0;
  Point strutAnchor;
  StrutParameters strut{0, 0, 0, 1, 1};
};

// ------------------------------------------------------ equation of motion

// What the equations of motion, the guards and the outputs need of an arm at
// one instant.
struct ArmState {
  double angle = 0, rate = 0;  // absolute angle, rad; rate, rad/s
  Direction direction;         // (cos, sin) of angle
  ArmPosition position;
  double belt = 0, spring = 0, stop = 0;  // torques on the arm (spring: or strut)
  double other = 0;                       // all of them but friction
  StrutGeometry strut{0, 0};
  double strutForce = 0;      // the strut spring's force
  double hydraulicForce = 0;  // F_h
};

// How far the pulley has moved along its arc from the nominal position,
// positive into the belt.
constexpr double armDisplacement(double armLength, int intoBelt, double angle,
                                 double nominalAngle) {
  return intoBelt * armLength * (angle - nominalAngle);
}

// All torques on the arm but friction: the belt's, the spring's or strut's,
// the stop's (counter-clockwise positive).
template <StateScalar T>
constexpr T armOtherTorque(const T& belt, const std::type_identity_t<T>& spring,
                           const std::type_identity_t<T>& stop) {
  return belt + spring + stop;
}

// The strut's torque on the arm: its force (spring and hydraulic, pushing
// apart) times d(length)/d(angle), by virtual work.
template <StateScalar T>
constexpr T strutTorque(const T& springForce, const std::type_identity_t<T>& hydraulicForce,
                        const std::type_identity_t<T>& lengthPerAngle) {
  return (springForce + hydraulicForce) * lengthPerAngle;
}

// J d2(angle)/dt2 = other torques + friction; a stuck arm stays where it is.
template <StateScalar T>
constexpr T frictionArmAcceleration(ArmMode mode, double inertia, const T& otherTorque,
                                    const std::type_identity_t<T>& friction) {
  return mode == ArmMode::Stuck ? T(0.0) : (otherTorque + friction) / inertia;
}

// --------------------------------------------------------------- contact

// An arm's guards, in this order: friction (2, mechanical) or check valve
// (1, hydraulic), end stops (2), contacts (one per pulley it can touch),
// clearances (one per span and pulley it can bring together).
constexpr int armGuardCount(bool hydraulic, bool hasStops, int contacts, int clearances) {
  return (hydraulic ? 1 : 2) + (hasStops ? 2 : 0) + contacts + clearances;
}

// Which of an arm's guards the one at `local` (0 .. armGuardCount - 1) is,
// and its index among those of its kind.
enum class ArmGuardKind { FrictionOrValve, Stop, Contact, Clearance };
struct ArmGuard {
  ArmGuardKind kind;
  int index;
};
constexpr ArmGuard armGuard(bool hydraulic, bool hasStops, int contacts, int local) {
  const int friction = hydraulic ? 1 : 2, stops = hasStops ? 2 : 0;
  if (local < friction) return {ArmGuardKind::FrictionOrValve, local};
  if (local < friction + stops) return {ArmGuardKind::Stop, local - friction};
  if (local < friction + stops + contacts) return {ArmGuardKind::Contact, local - friction - stops};
  return {ArmGuardKind::Clearance, local - friction - stops - contacts};
}

// The model has no contact between pulleys: an arm's pulley that touches
// another pulley ends the simulation (hybrid.hpp, haltReason). The guard is
// the clearance in squared form, |c - c_o|^2 - (r + r_o)^2: no square root,
// >= 0 while the discs are apart, zero where they touch.
constexpr double contactGuard(Point center, Point otherCenter, double radii) {
  const double dx = otherCenter.x - center.x, dy = otherCenter.y - center.y;
  return dx * dx + dy * dy - radii * radii;
}

inline std::string contactGuardName(std::string_view pulley, std::string_view other) {
  return std::string(pulley) + " touching " + std::string(other);
}

// The belt model has no contact between the belt and a pulley it is not
// routed over either: a span that an arm moves through such a pulley, or an
// arm's pulley pressed through a span, ends the simulation too. The guard is
// the squared clearance d^2 - r_o^2 of the pulley's disc from the span's
// straight part, d the distance from the pulley's centre c_o to the segment
// that starts at the tangent point a = c_a + rho_a (e_y, -e_x) (eq. 1, with
// e = (cos g, sin g)) and runs along e for the span's length l.
constexpr double clearanceGuard(Point leavingCenter, double rhoLeaving, Point unit, double length,
                                Point center, double radius) {
  const double px = center.x - (leavingCenter.x + rhoLeaving * unit.y);
  const double py = center.y - (leavingCenter.y - rhoLeaving * unit.x);
  const double along = px * unit.x + py * unit.y;  // the nearest point's distance from a
  const double s = along < 0 ? 0 : (along > length ? length : along);
  const double dx = px - s * unit.x, dy = py - s * unit.y;
  return dx * dx + dy * dy - radius * radius;
}

inline std::string clearanceGuardName(std::string_view span, std::string_view pulley) {
  return "span " + std::string(span) + " touching " + std::string(pulley);
}

namespace detail {
// "at t = T s WHAT (the arm at N deg): the belt model has no contact WITH; end
// stops would keep the arm clear", t in s and the arm's angle in rad.
inline std::string haltMessage(double t, const std::string& what, double angle,
                               std::string_view with, const std::string& arm = "the arm") {
  return "at t = " + formatShort(t, 6) + " s " + what + " (" + arm + " at " +
         formatDegrees(angle) + " deg): the belt model has no contact " + std::string(with) +
         "; end stops would keep the arm clear";
}
}  // namespace detail

// Why the simulation ends at time t with the arm at `angle` (rad).
inline std::string contactMessage(std::string_view tensioner, std::string_view pulley,
                                  std::string_view other, double angle, double t) {
  return detail::haltMessage(t,
                             "pulley " + std::string(pulley) + " on the arm of tensioner " +
                                 std::string(tensioner) + " touches pulley " + std::string(other),
                             angle, "between pulleys");
}

// `other`: a second tensioner whose arm moves the span or the pulley too
// (`angle` is the first one's).
inline std::string clearanceMessage(std::string_view tensioner, std::string_view span,
                                    std::string_view pulley, double angle, double t,
                                    std::string_view other = {}) {
  const std::string what = "span " + std::string(span) + " touches pulley " + std::string(pulley);
  if (other.empty())
    return detail::haltMessage(t, what + ", moved by the arm of tensioner " + std::string(tensioner),
                               angle, "with a pulley it is not routed over");
  return detail::haltMessage(t,
                             what + ", moved by the arms of tensioners " + std::string(tensioner) +
                                 " and " + std::string(other),
                             angle, "with a pulley it is not routed over",
                             "the arm of " + std::string(tensioner));
}

// ---------------------------------------------------------- feasibility

struct PulleyDisc {
  std::string_view name;
  Point center;
  double radius;
};

// Why an arm at `angle` is no position its tensioner can rest in: beyond an
// end stop (the equilibrium would need the arm to pass through it), or with
// its pulley in another pulley. Empty if it can.
inline std::string armInfeasibility(std::string_view tensioner, const StopParameters* stops,
                                    double angle, const PulleyDisc& own,
                                    std::span<const PulleyDisc> others) {
  if (stops && (angle < stops->min || angle > stops->max)) {
    const bool low = angle < stops->min;
    return "tensioner " + std::string(tensioner) + " would have to pass its " +
           (low ? "lower" : "upper") + " end stop to reach its equilibrium: the arm would be at " +
           formatDegrees(angle) + " deg, the stop is at " +
           formatDegrees(low ? stops->min : stops->max) +
           " deg";
  }
  for (const PulleyDisc& other : others) {
    const double dx = other.center.x - own.center.x, dy = other.center.y - own.center.y;
    if (std::sqrt(dx * dx + dy * dy) < own.radius + other.radius)
      return "tensioner " + std::string(tensioner) + " would have to move pulley " +
             std::string(own.name) + " through pulley " + std::string(other.name) +
             " to reach its equilibrium (the arm at " + formatDegrees(angle) + " deg)";
  }
  return {};
}

// The same for an arm with end stops, and for one without.
inline std::string armInfeasibility(std::string_view tensioner, const StopParameters& stops,
                                    double angle, const PulleyDisc& own,
                                    std::span<const PulleyDisc> others) {
  return armInfeasibility(tensioner, &stops, angle, own, others);
}
inline std::string armInfeasibility(std::string_view tensioner, double angle,
                                    const PulleyDisc& own, std::span<const PulleyDisc> others) {
  return armInfeasibility(tensioner, nullptr, angle, own, others);
}

}  // namespace beltc::rt

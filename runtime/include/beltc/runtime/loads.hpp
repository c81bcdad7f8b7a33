// Load torques on free pulleys (physics.md §1): constant, a table over time,
// a table over the pulley's own angle (periodic per revolution), or a table
// over its own speed (an alternator's electrical load, a bearing's drag). A
// load torque opposes the nominal rotation.
#pragma once

#include <numbers>
#include <span>

#include "beltc/runtime/tables.hpp"

namespace beltc::rt {

enum class LoadKind : unsigned char { None, Constant, OverTime, OverAngle, OverSpeed };

struct LoadTorque {
  LoadKind kind = LoadKind::None;
  double constant = 0;             // N*m
  // s (OverTime), rad in [0, 2 pi) (OverAngle) or rad/s (OverSpeed)
  std::span<const double> keys;
  std::span<const double> values;  // N*m

  // The torque at time t for a pulley at absolute angle `angle` (nominal
  // rotation plus deviation; 0 at the start of the simulation).
  // (T: the state's scalar type, for the angle.)
  template <StateScalar T>
  T at(double t, const T& angle) const {
    switch (kind) {
      case LoadKind::None:
        return T(0.0);
      case LoadKind::Constant:
        return T(constant);
      case LoadKind::OverTime:
        return T(interpolateClamped(keys, values, t));
      case LoadKind::OverAngle:
        return interpolatePeriodic(keys, values, 2 * std::numbers::pi, angle);
      case LoadKind::OverSpeed:
        return T(0.0);  // depends on the speed: atSpeed
    }
    return T(0.0);
  }

  // A load over speed at the pulley's absolute speed (rad/s), the end values
  // beyond the table. In the static equilibrium, at the nominal speed.
  template <StateScalar T>
  T atSpeed(const T& speed) const {
    return interpolateClamped(keys, values, speed);
  }

  // The load for the static equilibrium that starts an operating point: the
  // mean over a revolution for a table over angle, the value at t = 0 for a
  // table over time.
  double mean() const {
    switch (kind) {
      case LoadKind::None:
        return 0.0;
      case LoadKind::Constant:
        return constant;
      case LoadKind::OverTime:
        return interpolateClamped(keys, values, 0.0);
      case LoadKind::OverAngle:
        return periodicMean(keys, values, 2 * std::numbers::pi);
      case LoadKind::OverSpeed:
        return 0.0;  // depends on the speed: atSpeed
    }
    return 0.0;
  }
};

}  // namespace beltc::rt

// The records of the bodies the belt does not touch and of the couplings
// between bodies (physics.md §1, §5) in the model IR (compiler/ir.hpp): a
// rotor (an alternator's armature, a decoupler's hub, a damper's ring), a
// rotational spring-damper and a one-way clutch. Their checks: rotor.cpp,
// coupling.cpp; their equations: rotor_equations.cpp.
#pragma once

#include <string>

#include "compiler/elements/pulley.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

struct Rotor {
  std::string name;
  Location location;
  bool prescribed = false;  // the crank's hub: rotation prescribed by the excitation
  int excitation = -1;      // index into Model::excitations, -1: uniform rotation
  double inertia = 0;       // kg*m^2 (free rotors)
  LoadTorque load;          // opposing the nominal rotation
  // Lowering:
  int pulley = -1;  // the pulley its chain of couplings starts at: it turns at its nominal speed
  int coordinate = -1;  // index of the rotation deviation in the state, -1 if prescribed
};

// A body a coupling joins: a pulley or a rotor, by index.
struct Body {
  enum class Kind { Pulley, Rotor };
  Kind kind = Kind::Pulley;
  int index = -1;
  bool operator==(const Body&) const = default;
};

struct Coupling {
  enum class Kind { Spring, OneWayClutch };
  std::string name;
  Location location;
  Kind kind = Kind::Spring;
  Body driving, driven;
  // Spring: M = preload + rate dtheta + damping domega (physics.md §5),
  // and a Coulomb friction beside it (0: none).
  double preload = 0, rate = 0, damping = 0, friction = 0;
  // One-way clutch: M = stiffness psi^exponent engaged; drag always.
  double stiffness = 0, exponent = 1, dragViscous = 0, dragCoulomb = 0;

  bool isClutch() const { return kind == Kind::OneWayClutch; }
  // Its declaration's keyword: "coupling", "clutch".
  const char* keyword() const { return isClutch() ? "clutch" : "coupling"; }
  // Whether a Coulomb term can hold its bodies together: a clutch's drag
  // (its Held mode), a spring's friction (stick-slip).
  bool holds() const { return isClutch() ? dragCoulomb > 0 : friction > 0; }
};

}  // namespace beltc::ir

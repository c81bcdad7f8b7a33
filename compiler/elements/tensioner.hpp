// A tensioner's record in the model IR (compiler/ir.hpp). Its checks:
// tensioner.cpp, mechanical_tensioner.cpp, hydraulic_tensioner.cpp; its
// equations: tensioner_equations.cpp.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

// The arm's end stops (either kind): the arm angles at which it meets them
// and the Hunt–Crossley contact law (physics.md §3).
struct EndStops {
  double min = 0, max = 0;  // rad, absolute arm angles
  double stiffness = 0;     // N*m/rad
  double damping = 0;       // N*m*s/rad^2 (Hunt-Crossley: per rad of penetration)
  Location location;        // for diagnostics about the stops
};

// The mechanical tensioner's torsion spring and Coulomb friction (physics.md §3).
struct TorsionSpring {
  double torque = 0;             // N*m at the nominal angle, positive into the belt
  // Given in catalogue form, the torque at the free arm (`free_arm_torque`),
  // N*m into the belt: `torque` follows once the lowering knows which way is
  // into the belt.
  std::optional<double> torqueAtFreeArm;
  double rate = 0;               // N*m/rad
  double frictionLoading = 0;    // N*m, while the arm moves out of the belt
  double frictionUnloading = 0;  // N*m, while it moves into the belt
};

// The hydraulic tensioner's strut, from a point on the arm to a fixed anchor:
// a preloaded spring beside an oil damper behind a check valve (physics.md §4).
struct HydraulicStrut {
  double attachment = 0;    // m from the pivot along the arm
  Vec2 anchor;              // m
  double preload = 0;       // N at the nominal length, pushing the strut apart
  double rate = 0;          // N/m
  double oilStiffness = 0;  // c, N/m (series stiffness of oil and housing)
  double oilDamping = 0;    // d, N*s/m
  double length = 0;        // m, nominal (lowering)
};

// A lever turning about a fixed pivot and carrying a pulley at its end
// (physics.md §3 and §4): the mechanical tensioner (torsion spring and
// Coulomb friction) or the hydraulic one (a strut with a preloaded spring and
// an oil damper behind a check valve). Angles are absolute, counter-clockwise
// positive; "into the belt" is the sense of rotation that lengthens the belt
// path.
struct Tensioner {
  std::string name;
  Location location;
  Vec2 pivot;               // m
  double armLength = 0;     // m, pivot to pulley centre
  double nominalAngle = 0;  // rad, direction pivot -> pulley in the nominal layout
  double armInertia = 0;    // kg*m^2 about the pivot, without the pulley
  double pulleyMass = 0;    // kg, at the arm's end (adds m L^2)
  bool locked = false;      // held at the nominal angle (checking only: it leaves the model)
  std::optional<EndStops> stops;
  // In catalogue form (`free_arm` and `load_stop` instead of `stops`): the
  // angle the arm rests at without a belt, one of the stops, which the
  // lowering checks lies into the belt from the nominal angle.
  std::optional<double> freeArm;
  // What turns the arm into the belt: `type = mechanical` or `hydraulic`.
  std::variant<TorsionSpring, HydraulicStrut> type;
  Location springLocation;  // the spring's or strut's preload, for diagnostics about it

  const TorsionSpring* spring() const { return std::get_if<TorsionSpring>(&type); }
  const HydraulicStrut* strut() const { return std::get_if<HydraulicStrut>(&type); }
  HydraulicStrut* strut() { return std::get_if<HydraulicStrut>(&type); }
  bool hydraulic() const { return strut() != nullptr; }

  // Lowering:
  int pulley = -1;         // the pulley on the arm
  int coordinate = -1;     // index of the arm angle's deviation in the state
  int internalState = -1;  // hydraulic: index of the damper force in the state
  int intoBelt = 0;        // +1 if a counter-clockwise turn presses the pulley into the belt
  // The pulleys the arm's pulley can reach as the arm turns (fixed ones within
  // r + r_o of the circle its centre moves on; another arm's pulley if the
  // two arms can meet, listed by the first of the two tensioners): touching
  // one of them ends the simulation (a contact guard each).
  std::vector<int> contacts;
  // A span and a pulley it is not routed over that the arm can bring
  // together: a span with an end on the arm's pulley and a pulley it can pass
  // through, or a span the arm's pulley can be pressed through (lower.cpp,
  // findClearances). The belt touching the pulley ends the simulation (a
  // clearance guard each).
  struct Clearance {
    int span = -1;
    int pulley = -1;
    int otherTensioner = -1;  // a second arm that moves the span or the pulley too
    bool operator==(const Clearance&) const = default;
  };
  std::vector<Clearance> clearances;
};

}  // namespace beltc::ir

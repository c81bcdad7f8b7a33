// The elements' own parts of a drive's equations (drive_parts.hpp), called by
// the driver (compiler/drive_equations.cpp) in the order of the model
// functions' statements.
#pragma once

#include <string>
#include <vector>

#include "compiler/drive_parts.hpp"

namespace beltc::eq {

// The pulleys (physics.md §1-2): radius, centre, inertia and load; the
// rotation as state or from the crank; the equation of motion; speed and hub
// load outputs; kinetic energy (compiler/elements/pulley_equations.cpp).
class PulleyEquations : public DrivePart {
 public:
  explicit PulleyEquations(DriveContext& c) : DrivePart(c) {}

  // Whether a load is taken at its mean in the static equilibrium.
  bool loadsAtMean() const;
  void coordinateSources();
  // `clearanceFrom[i]`: a clearance guard needs the span leaving pulley i.
  void constants(std::vector<bool> clearanceFrom);
  void states();
  // The nominal speeds, from the belt speed.
  void operatingPoint(Block& op);
  // The belt displacement at each pulley, from the crank's motion.
  void kinematics();
  void rhs(Block& r);
  void outputSpeeds();
  // The hub loads, with `centrifugal` the belt's m' v^2.
  void outputHubLoads(SlotId centrifugal);
  void energy(Block& e, SlotId sum);

 private:
  void pulleyConstants(const ir::Pulley& p);
  bool nextToAMovingSpan(const ir::Pulley& p) const;

  std::vector<bool> clearanceFrom_;
};

// The spans (physics.md §2, eqs 1-6): parameters and nominal geometry, the
// taut/slack mode and its guard, stretch, rate and tension, force outputs,
// strain energy and damping (compiler/elements/span_equations.cpp).
class SpanEquations : public DrivePart {
 public:
  explicit SpanEquations(DriveContext& c) : DrivePart(c) {}

  void constants();
  void modes();
  // After the pulleys' and the arms' kinematics.
  void kinematics();
  void guards();
  // The span modes from their tensions.
  void reset(Block& r);
  void outputs();
  void energy(Block& e, SlotId sum);
  void dissipation(Block& d, SlotId sum);

 private:
  void spanConstants(std::size_t k);
  void spanKinematics(std::size_t k);
  // d(stretch)/d(centre) times the centre's velocity, for an end on an arm.
  NodeId plusCenterVelocity(NodeId sum, SlotId partials, const ir::Pulley& p, bool leaving);
};

// Belt slip by the capstan law (physics.md §6, eq. 13): each slip-capable
// pulley's slip state, its stuck or sliding mode and the guards that switch
// it, the slip rates that hold eq. (13) at equality (one kernel over the
// route, the neighbours' coupling solved exactly), the spans' forces with
// them, outputs and the power the sliding takes
// (compiler/elements/slip_equations.cpp).
class SlipEquations : public DrivePart {
 public:
  explicit SlipEquations(DriveContext& c) : DrivePart(c) {}

  // Whether any pulley can slip (then a guard of theirs can end a run).
  bool any() const;
  void constants();
  // Before the pulleys' kinematics (the belt displacement includes the slip).
  void states();
  void modes();
  // After the spans' kinematics: the slip rates, then the spans next to a
  // slip-capable pulley take them into their stretch rate and tension.
  void kinematics();
  void rhs(Block& r);
  void guards();
  // The modes stuck: before the reset's Compute.
  void reset(Block& r);
  void outputs();
  void dissipation(Block& d, SlotId sum);

 private:
  struct SlipSlots {
    SlotId friction = -1, capstan = -1, mode = -1;
    // Creep (its rate, and that rate where the belt sticks), the sliding
    // rate from the route, and ds/dt in all.
    SlotId creep = -1, creeping = -1, slide = -1, rate = -1;
  };
  static bool slips(const ir::Pulley& p) { return p.slipState >= 0; }
  static bool creeps(const ir::Pulley& p) { return p.slip == ir::SlipModel::Creep; }
  // The spans next to pulleys of `which` take the pulleys' `rate` slots into
  // their stretch rate and tension (eqs 3, 6).
  void withRates(bool (*which)(const ir::Pulley&), SlotId SlipSlots::*rate,
                 const std::string& prefix, const std::string& what);
  SlipSlots& of(const ir::Pulley& p) { return slips_[index(p)]; }
  NodeId capstan(const ir::Pulley& p);

  std::vector<SlipSlots> slips_;
  SlotId ring_ = -1;
};

// The crank's excitation (physics.md §8): engine orders or a measured cycle,
// and the crank's motion from it (compiler/elements/excitation_equations.cpp).
class ExcitationEquations : public DrivePart {
 public:
  explicit ExcitationEquations(DriveContext& c) : DrivePart(c) {}

  // The orders' amplitudes and phases (or the series' spline over the
  // engine cycle of `cycleAngle`).
  void constants(SlotId cycleAngle);
  // The orders at the operating point's speed.
  void operatingPoint(Block& op);
  // The crank's deviation from uniform rotation (an rt::CrankMotion).
  NodeId crankMotion();
  NodeId unlessUniform(NodeId uniform, NodeId excited);
  // Its acceleration (0 in the static equilibrium), an expression evaluated
  // only where it is used.
  NodeId crankAcceleration();

 private:
  // The excitation of the crank, or none (uniform rotation).
  const ir::Excitation* excitation() const;
  // A speed-dependent value at the operating point: a constant, or a table
  // over speed interpolated there.
  NodeId speedDependent(const std::string& name, const ir::SpeedDependent& v, const char* unit);

  SlotId harmonics_ = -1, series_ = -1;
  std::vector<double> harmonicOrders_;
  std::vector<NodeId> harmonicAmplitudes_, harmonicPhases_;
};

// The rotors and the couplings between bodies (physics.md §1, §5): each
// rotor's inertia, load and rotation (its nominal speed its pulley's), the
// couplings' relative rotation and torque on the bodies they join, the
// modes and guards of the clutches and of the couplings with friction,
// outputs, energy and dissipation (compiler/elements/rotor_equations.cpp).
class RotorEquations : public DrivePart {
 public:
  explicit RotorEquations(DriveContext& c) : DrivePart(c) {}

  // Whether a rotor's load is taken at its mean in the static equilibrium.
  bool loadsAtMean() const;
  void coordinateSources();
  void constants();
  void states();
  void modes();
  // After the pulleys' nominal speeds.
  void operatingPoint(Block& op);
  // The couplings' motion and torques: after the spans' kinematics (a clutch
  // held by its drag takes the belt's torque), before the bodies' rhs.
  void kinematics();
  void rhs(Block& r);
  void guards();
  // The clutch modes from the state, after a Compute.
  void reset(Block& r);
  void outputSpeeds();
  void outputs();
  void energy(Block& e, SlotId sum);
  void dissipation(Block& d, SlotId sum);

 private:
  struct CouplingSlots {
    SlotId parameters = -1, mode = -1, offset = -1;
    SlotId relativeAngle = -1, relativeRate = -1, windUp = -1, torque = -1;
  };
  BodySlots& body(const ir::Body& b);
  NodeId angleOf(const ir::Body& b);
  NodeId rateOf(const ir::Body& b);
  const std::string& nameOf(const ir::Body& b) const { return ir::nameOf(m_, b); }
  void frictionGuards(std::size_t k);
  bool prescribed(const ir::Body& b) const;
  NodeId otherTorque(const ir::Body& b, std::size_t except);
  NodeId heldTorque(std::size_t k);

  std::vector<CouplingSlots> couplings_;
};

// The tensioners' arms (physics.md §3-4): the mechanical arm's spring and
// stick-slip friction, the hydraulic arm's strut and check valve, the end
// stops, and the contacts and clearances whose guards end a run
// (compiler/elements/tensioner_equations.cpp).
class TensionerEquations : public DrivePart {
 public:
  explicit TensionerEquations(DriveContext& c) : DrivePart(c) {}

  // What the static equilibrium leaves out for these arms, in the static
  // flag's comment ("no friction on the arms", ...).
  std::vector<std::string> staticOmissions() const;
  // Whether a guard of theirs ends a run (a contact or a clearance).
  bool halts() const;
  // Whether a clearance guard needs the span that leaves pulley `pulley`.
  bool guardsSpanLeaving(int pulley) const;
  void coordinateSources();
  void constants();
  void states();
  void modes();
  // The arms' angle, rate, direction and position: before the spans'.
  void kinematics();
  // The torques on the arms: after the spans'.
  void torques();
  void rhs(Block& r);
  void guards();
  void afterSwitch();
  // The stop modes from the angles: before the span modes.
  void resetStops(Block& r);
  // The friction and valve modes, with the span modes set.
  void resetModes(Block& r);
  void outputs();
  void energy(Block& e, SlotId sum);
  void dissipation(Block& d, SlotId sum);
  void infeasibility();

 private:
  // Whether a mechanical arm's friction can hold it (stick-slip modes and
  // guards); without friction it slides freely: no modes, no events.
  static bool sticks(const ir::Tensioner& t);

  struct ArmSlots {
    bool hydraulic = false;
    bool sticks = false;
    SlotId pivot = -1, armLength = -1, nominalAngle = -1, nominalDirection = -1, inertia = -1,
           intoBelt = -1, strutAttachment = -1, strutAnchor = -1, strut = -1, springTorque = -1,
           springRate = -1, friction = -1, stops = -1;
    SlotId angleState = -1, rateState = -1, damperState = -1;
    SlotId armMode = -1, stopMode = -1, valveMode = -1;
    SlotId angle = -1, rate = -1, direction = -1, position = -1, belt = -1, stop = -1,
           strutGeometry = -1, strutForce = -1, hydraulicForce = -1, spring = -1, other = -1;
  };
  ArmSlots& arm(const ir::Tensioner& t) {
    return arms_[static_cast<std::size_t>(&t - m_.tensioners.data())];
  }
  void armConstants(const ir::Tensioner& t);
  void armTorques(const ir::Tensioner& t);
  void armGuards(const ir::Tensioner& t);
  // The angle of an arm as the messages give it: nominal plus deviation.
  NodeId armAngleNow(const ArmSlots& a);
  // The strut's rate of lengthening.
  NodeId strutRate(const ArmSlots& a);

  std::vector<ArmSlots> arms_;
};

}  // namespace beltc::eq

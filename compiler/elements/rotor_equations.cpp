// The rotors' and the couplings' part of a drive's equations (physics.md §1,
// §5): a rotor's inertia, load and rotation deviation (from the nominal
// rotation of the pulley its chain starts at), each coupling's relative
// rotation and rate (driving less driven), its torque on the driven body and
// against the driving one; the modes of those with a Coulomb term or a
// one-way action (a clutch engaged, free-wheeling or held by its drag; a
// coupling's friction stuck or sliding) with their guards, where the torque
// that holds the two bodies together decides; the outputs, energy and
// dissipation.
#include <algorithm>

#include "compiler/elements/equations.hpp"

namespace beltc::eq {

bool RotorEquations::loadsAtMean() const {
  return std::any_of(m_.rotors.begin(), m_.rotors.end(),
                     [](const ir::Rotor& r) { return atMean(r.load); });
}

BodySlots& RotorEquations::body(const ir::Body& b) {
  if (b.kind == ir::Body::Kind::Pulley) return pulleys_[static_cast<std::size_t>(b.index)];
  return c_.rotors[static_cast<std::size_t>(b.index)];
}

bool RotorEquations::prescribed(const ir::Body& b) const {
  return ir::prescribed(m_, b);
}

// A prescribed body (the crank, or its hub) turns with the crank's motion.
NodeId RotorEquations::angleOf(const ir::Body& b) {
  if (prescribed(b)) return call(Kernel::CrankAngle, {ref(c_.crank)});
  return ref(body(b).angle);
}

NodeId RotorEquations::rateOf(const ir::Body& b) {
  if (prescribed(b)) return call(Kernel::CrankRate, {ref(c_.crank)});
  return ref(body(b).rate);
}

void RotorEquations::coordinateSources() {
  for (const ir::Rotor& r : m_.rotors)
    if (r.coordinate >= 0) coordinateSource(r.coordinate, r.location);
}

void RotorEquations::constants() {
  c_.rotors.resize(m_.rotors.size());
  for (std::size_t i = 0; i < m_.rotors.size(); ++i) {
    const ir::Rotor& r = m_.rotors[i];
    BodySlots& s = c_.rotors[i];
    const std::string what = "rotor " + r.name + ": turns with " + pulley(r.pulley).name;
    if (r.prescribed) continue;  // the crank's hub: it turns with the crank's motion
    s.inertia = b_.constant("kInertia_" + r.name, r.inertia, "kg*m^2", what, r.location);
    loadConstants(r.name, r.load, s);
  }
  couplings_.resize(m_.couplings.size());
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    const std::string what = std::string(c.keyword()) + " " + c.name + ": " + nameOf(c.driving) +
                             " drives " + nameOf(c.driven);
    couplings_[k].parameters =
        c.isClutch()
            ? b_.constant(
                  "kClutch_" + c.name,
                  call(Kernel::MakeClutch,
                       {num(c.stiffness), num(c.exponent), num(c.dragViscous), num(c.dragCoulomb)}),
                  "", what + "; c [N*m/rad^e], e, drag [N*m*s/rad], free-wheeling drag [N*m]",
                  c.location)
            : b_.constant("kCoupling_" + c.name,
                          call(Kernel::MakeSpringCoupling,
                               {num(c.preload), num(c.rate), num(c.damping), num(c.friction)}),
                          "",
                          what +
                              "; preload [N*m], rate [N*m/rad], damping [N*m*s/rad], friction "
                              "[N*m]",
                          c.location);
  }
}

void RotorEquations::states() {
  const int q = m_.coordinateCount;
  for (std::size_t i = 0; i < m_.rotors.size(); ++i) {
    const ir::Rotor& r = m_.rotors[i];
    if (r.prescribed) continue;
    c_.rotors[i].angle = b_.state("kAngle_" + r.name, r.coordinate, "rad",
                                  r.name + " rotation deviation", r.location);
    c_.rotors[i].rate = b_.state("kRate_" + r.name, q + r.coordinate, "rad/s",
                                 r.name + " rotation rate", r.location);
  }
}

void RotorEquations::modes() {
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    if (!c.isClutch()) {
      if (c.holds())
        couplings_[k].mode = b_.slot("couplingMode_" + c.name, Type::CouplingMode, Storage::Mode,
                                     "", "stuck or sliding, forward or back");
      continue;
    }
    couplings_[k].mode = b_.slot("clutchMode_" + c.name, Type::ClutchMode, Storage::Mode, "",
                                 "engaged, free-wheeling or held by its drag");
    couplings_[k].offset =
        b_.slot("clutchOffset_" + c.name, Type::Real, Storage::Mode, "rad",
                "the relative rotation at which it engaged: the wind-up is counted from it");
  }
}

void RotorEquations::operatingPoint(Block& op) {
  for (std::size_t i = 0; i < m_.rotors.size(); ++i) {
    const ir::Rotor& r = m_.rotors[i];
    BodySlots& s = c_.rotors[i];
    s.nominalSpeed = pulleys_[static_cast<std::size_t>(r.pulley)].nominalSpeed;
    loadAtOperatingPoint(op, r.name, r.load, s);
  }
}

// The torques on a body but those of coupling `except` (all the others'
// are set), less its load: T in J dw/dt = T + M.
NodeId RotorEquations::otherTorque(const ir::Body& b, std::size_t except) {
  const BodySlots& s = body(b);
  const NodeId q =
      withCouplings(b.kind == ir::Body::Kind::Pulley ? beltTorque(pulley(b.index)) : num(0.0), s,
                    static_cast<int>(except));
  return call(Kernel::Subtract, {q, loadNow(ir::loadOf(m_, b), s)});
}

// The torque that keeps a clutch's bodies together (its Held mode).
NodeId RotorEquations::heldTorque(std::size_t k) {
  const ir::Coupling& c = m_.couplings[k];
  if (prescribed(c.driving))
    return call(Kernel::ClutchHeldTorqueByPrescribed,
                {c_.crankAcceleration, ref(body(c.driven).inertia), otherTorque(c.driven, k)});
  return call(Kernel::ClutchHeldTorque, {ref(body(c.driving).inertia), otherTorque(c.driving, k),
                                         ref(body(c.driven).inertia), otherTorque(c.driven, k)});
}

// The relative motion, then the torques: the springs' and the clutches',
// then (they take the others' as given) those of the clutches whose drag
// can hold them. After the spans' kinematics: a held clutch's torque takes
// the belt's.
void RotorEquations::kinematics() {
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    CouplingSlots& s = couplings_[k];
    s.relativeAngle = b_.kinematic(
        "relativeAngle_" + c.name, call(Kernel::Subtract, {angleOf(c.driving), angleOf(c.driven)}),
        "rad", c.name + ": " + nameOf(c.driving) + " less " + nameOf(c.driven), c.location);
    s.relativeRate =
        b_.kinematic("relativeRate_" + c.name,
                     call(Kernel::Subtract, {rateOf(c.driving), rateOf(c.driven)}), "rad/s");
    if (c.isClutch())
      s.windUp =
          b_.kinematic("windUp_" + c.name,
                       call(Kernel::ClutchWindUp, {ref(s.relativeAngle), ref(s.offset)}), "rad");
  }
  for (const bool holding : {false, true}) {
    for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
      const ir::Coupling& c = m_.couplings[k];
      CouplingSlots& s = couplings_[k];
      if (c.holds() != holding) continue;
      if (!c.isClutch()) {
        const NodeId spring = call(Kernel::SpringCouplingTorque,
                                   {ref(s.parameters), ref(s.relativeAngle), ref(s.relativeRate)});
        // With friction: stuck, what keeps the bodies together; sliding,
        // +- M_f beside the spring; none in the static equilibrium.
        s.torque = b_.kinematic(
            "torque_" + c.name,
            holding ? b_.select(isStatic(), spring,
                                b_.select(call(Kernel::CouplingStuck, {ref(s.mode)}), heldTorque(k),
                                          call(Kernel::FrictionCouplingTorque,
                                               {ref(s.parameters), ref(s.mode),
                                                ref(s.relativeAngle), ref(s.relativeRate)})))
                    : spring,
            "N*m",
            "on " + nameOf(c.driven) + ": M = M0 + k dtheta + d domega" +
                (holding ? " +- M_f sliding; stuck, what keeps the bodies together" : ""));
      } else {
        const NodeId free = call(Kernel::ClutchTorque, {ref(s.parameters), ref(s.mode),
                                                        ref(s.windUp), ref(s.relativeRate)});
        s.torque = b_.kinematic(
            "torque_" + c.name,
            holding ? b_.select(call(Kernel::ClutchHeld, {ref(s.mode)}), heldTorque(k), free)
                    : free,
            "N*m",
            "on " + nameOf(c.driven) + ": M = c psi^e engaged, plus drag" +
                (holding ? "; held by the drag, what keeps the bodies together" : ""));
      }
      if (!prescribed(c.driven))
        body(c.driven).couplings.push_back({s.torque, false, static_cast<int>(k)});
      if (!prescribed(c.driving))
        body(c.driving).couplings.push_back({s.torque, true, static_cast<int>(k)});
    }
  }
}

void RotorEquations::rhs(Block& r) {
  for (std::size_t i = 0; i < m_.rotors.size(); ++i) {
    const ir::Rotor& rotor = m_.rotors[i];
    if (rotor.prescribed) continue;
    const BodySlots& s = c_.rotors[i];
    b_.derivative(r, s.angle, ref(s.rate),
                  rotor.name + ": J dw/dt = the couplings' torques - M_load", rotor.location);
    const NodeId load = loadNow(rotor.load, s);
    b_.derivative(
        r, s.rate,
        call(Kernel::CoordinateAcceleration, {ref(s.inertia), withCouplings(num(0.0), s), load}));
  }
}

// A coupling with friction: sliding, the relative rate reaching zero;
// stuck, the friction's share of what keeps the bodies together reaching
// +-M_f. The new mode follows from that share at the switch (stuck: the
// driven body takes the driving one's speed).
void RotorEquations::frictionGuards(std::size_t k) {
  const ir::Coupling& c = m_.couplings[k];
  const CouplingSlots& s = couplings_[k];
  for (int side = 0; side < 2; ++side) {
    Guard& g = guard(
        "kGuard_" + c.name + "_Friction" + std::to_string(side),
        call(Kernel::CouplingGuard, {ref(s.parameters), ref(s.mode), integer(side),
                                     ref(s.relativeAngle), ref(s.relativeRate), ref(s.torque)}),
        call(Kernel::CouplingGuardName, {b_.text(c.name), ref(s.mode), integer(side)}), c.location);
    b_.compute(g.onSwitch);
    const SlotId held = b_.defined("held_" + c.name, heldTorque(k), Storage::Local, g.onSwitch,
                                   "N*m", "the torque that would keep its bodies together");
    b_.set(g.onSwitch, s.mode,
           call(Kernel::CouplingModeAfterSwitch,
                {ref(s.parameters), ref(s.mode), integer(side), ref(s.relativeAngle), ref(held)}));
    // Every switch is where the speeds are equal (come to rest, or stuck):
    // exactly so, that the next mode starts from domega = 0.
    b_.set(g.onSwitch, body(c.driven).rate, rateOf(c.driving));
  }
}

void RotorEquations::guards() {
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    if (!c.isClutch()) {
      if (c.holds()) frictionGuards(k);
      continue;
    }
    const CouplingSlots& s = couplings_[k];
    for (int side = 0; side < (c.holds() ? 2 : 1); ++side) {
      Guard& g = guard(
          "kGuard_" + c.name + "_Clutch" + std::to_string(side),
          side == 0
              ? call(Kernel::ClutchGuard,
                     {ref(s.mode), ref(s.windUp), ref(s.relativeRate), ref(s.torque)})
              : call(Kernel::ClutchOverrunGuard, {ref(s.parameters), ref(s.mode), ref(s.torque)}),
          call(Kernel::ClutchGuardName, {b_.text(c.name), ref(s.mode), integer(side)}), c.location);
      // Where the speeds met, the driven body takes the driving one's speed
      // exactly; the new mode follows from what would hold the bodies
      // together now; engaging, the wind-up is counted from the relative
      // rotation now.
      b_.compute(g.onSwitch);
      const SlotId held = b_.defined("held_" + c.name, heldTorque(k), Storage::Local, g.onSwitch,
                                     "N*m", "the torque that would hold its bodies together");
      b_.set(g.onSwitch, body(c.driven).rate,
             call(Kernel::ClutchDrivenRateAfterSwitch,
                  {ref(s.mode), rateOf(c.driving), ref(body(c.driven).rate)}));
      b_.set(g.onSwitch, s.mode,
             call(Kernel::ClutchModeAfterSwitch,
                  {ref(s.parameters), ref(s.mode), integer(side), ref(held)}));
      b_.set(g.onSwitch, s.offset,
             call(Kernel::ClutchOffsetAfterSwitch,
                  {ref(s.mode), ref(s.relativeAngle), ref(s.offset)}));
    }
  }
}

// At a start the wind-up is the static equilibrium's relative rotation (the
// offset 0); the static equilibrium itself holds every clutch engaged.
void RotorEquations::reset(Block& r) {
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    const CouplingSlots& s = couplings_[k];
    if (!c.isClutch()) {
      // With friction: sliding the way the bodies move, or as come to rest.
      if (c.holds())
        b_.set(r, s.mode,
               b_.select(isStatic(), b_.number(0, Type::CouplingMode),
                         call(Kernel::CouplingModeOf, {ref(s.parameters), ref(s.relativeAngle),
                                                       ref(s.relativeRate), heldTorque(k)})));
      continue;
    }
    b_.set(r, s.offset, num(0.0));
    b_.set(r, s.mode,
           b_.select(isStatic(), b_.number(1, Type::ClutchMode),
                     call(Kernel::ClutchModeOf, {ref(s.relativeAngle), ref(s.relativeRate)})));
  }
}

void RotorEquations::outputSpeeds() {
  for (std::size_t i = 0; i < m_.rotors.size(); ++i)
    output(m_.rotors[i].name + ".speed", "rpm", kRpm, rt::Statistic::Irregularity,
           call(Kernel::Add, {ref(c_.rotors[i].nominalSpeed),
                              rateOf({ir::Body::Kind::Rotor, static_cast<int>(i)})}));
}

void RotorEquations::outputs() {
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    const CouplingSlots& s = couplings_[k];
    output(c.name + ".speed_difference", "rpm", kRpm, rt::Statistic::MinMeanMax,
           ref(s.relativeRate));
    output(c.name + ".torque", "N*m", 1.0, rt::Statistic::MinMax, ref(s.torque));
    output(c.name + ".windup", "deg", kDegrees, rt::Statistic::MinMax,
           c.isClutch() ? call(Kernel::EngagedWindUp, {ref(s.mode), ref(s.windUp)})
                        : ref(s.relativeAngle));
    if (c.isClutch())
      output(c.name + ".engaged", "1", 1.0, rt::Statistic::Fraction,
             call(Kernel::EngagedFraction, {ref(s.mode)}));
    else if (c.holds())
      output(c.name + ".stuck", "1", 1.0, rt::Statistic::Fraction,
             call(Kernel::StuckFraction, {ref(s.mode)}));
  }
}

void RotorEquations::energy(Block& e, SlotId sum) {
  for (std::size_t i = 0; i < m_.rotors.size(); ++i)
    if (!m_.rotors[i].prescribed)
      b_.accumulate(e, sum, kinetic(c_.rotors[i].inertia, ref(c_.rotors[i].rate)));
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const CouplingSlots& s = couplings_[k];
    b_.accumulate(
        e, sum,
        m_.couplings[k].isClutch()
            ? call(Kernel::ClutchEnergy, {ref(s.parameters), ref(s.mode), ref(s.windUp)})
            : call(Kernel::SpringCouplingEnergy, {ref(s.parameters), ref(s.relativeAngle)}));
  }
}

void RotorEquations::dissipation(Block& d, SlotId sum) {
  for (std::size_t k = 0; k < m_.couplings.size(); ++k) {
    const ir::Coupling& c = m_.couplings[k];
    const CouplingSlots& s = couplings_[k];
    b_.accumulate(
        d, sum,
        c.isClutch()
            ? call(Kernel::ClutchDissipation, {ref(s.parameters), ref(s.mode), ref(s.relativeRate)})
            : call(Kernel::SpringCouplingDissipation, {ref(s.parameters), ref(s.relativeRate)}));
    if (!c.isClutch() && c.holds())
      b_.accumulate(d, sum,
                    call(Kernel::CouplingFrictionDissipation,
                         {ref(s.parameters), ref(s.mode), ref(s.relativeRate)}));
  }
}

}  // namespace beltc::eq

// The tensioners' part of a drive's equations (physics.md §3-4): per arm
// its constants, state and modes, the torques on it, its equation of motion
// (and the damper force's), the guards of its friction or check valve, its
// stops, contacts and clearances, its outputs, energy and dissipation, and
// why a state is not a position it can take.
#include "compiler/elements/equations.hpp"

namespace beltc::eq {

std::vector<std::string> TensionerEquations::staticOmissions() const {
  bool friction = false, valves = false, stops = false;
  for (const ir::Tensioner& t : m_.tensioners) {
    friction = friction || sticks(t);
    valves = valves || t.hydraulic();
    stops = stops || t.stops;
  }
  std::vector<std::string> omitted;
  if (friction) omitted.emplace_back("no friction on the arms");
  if (valves) omitted.emplace_back("check valves open");
  if (stops) omitted.emplace_back("no stops");
  return omitted;
}

bool TensionerEquations::halts() const {
  for (const ir::Tensioner& t : m_.tensioners)
    if (!t.contacts.empty() || !t.clearances.empty()) return true;
  return false;
}

bool TensionerEquations::guardsSpanLeaving(int pulley) const {
  for (const ir::Tensioner& t : m_.tensioners)
    for (const ir::Tensioner::Clearance& c : t.clearances)
      if (span(c.span).from == pulley) return true;
  return false;
}

bool TensionerEquations::sticks(const ir::Tensioner& t) {
  const ir::TorsionSpring* spring = t.spring();
  return spring && (spring->frictionLoading > 0 || spring->frictionUnloading > 0);
}

void TensionerEquations::coordinateSources() {
  for (const ir::Tensioner& t : m_.tensioners) coordinateSource(t.coordinate, t.location);
}

void TensionerEquations::constants() {
  arms_.resize(m_.tensioners.size());
  for (const ir::Tensioner& t : m_.tensioners) armConstants(t);
}

void TensionerEquations::armConstants(const ir::Tensioner& t) {
  ArmSlots& a = arm(t);
  const std::string& n = t.name;
  a.hydraulic = t.hydraulic();
  a.sticks = sticks(t);
  const rt::TensionerParameters r = runtimeTensioner(t);  // as the rigs have them
  const auto pointOf = [&](rt::Point v) { return call(Kernel::MakePoint, {num(v.x), num(v.y)}); };
  a.pivot = b_.constant("kPivot_" + n, pointOf(r.pivot), "m",
                        "tensioner " + n + "): " + (a.hydraulic ? "hydraulic" : "mechanical") +
                            ", carries " + pulley(t.pulley).name + "; a " +
                            (t.intoBelt > 0 ? "counter-clockwise" : "clockwise") +
                            " turn presses it into the belt",
                        t.location);
  a.armLength = b_.constant("kArmLength_" + n, t.armLength, "m");
  a.nominalAngle = b_.constant("kNominalAngle_" + n, t.nominalAngle, "rad");
  a.nominalDirection = b_.constant(
      "kNominalDirection_" + n,
      call(Kernel::MakeDirection, {num(r.nominalDirection.cos), num(r.nominalDirection.sin)}), "",
      "its cos, sin");
  a.inertia =
      b_.constant("kInertia_" + n, r.inertia, "kg*m^2",
                  "arm and pulley about the pivot: J_arm + m L^2 = " + rt::roundTrip(t.armInertia) +
                      " + " + rt::roundTrip(t.pulleyMass) + " L^2");
  a.intoBelt = b_.constant("kIntoBelt_" + n, integer(t.intoBelt));
  if (a.hydraulic) {
    a.strutAttachment =
        b_.constant("kStrutAttachment_" + n, r.strutAttachment, "m", "along the arm");
    a.strutAnchor = b_.constant("kStrutAnchor_" + n, pointOf(r.strutAnchor), "m");
    a.strut = b_.constant("kStrut_" + n,
                          call(Kernel::MakeStrut,
                               {num(r.strut.preload), num(r.strut.rate), num(r.strut.nominalLength),
                                num(r.strut.oilStiffness), num(r.strut.oilDamping)}),
                          "", "preload [N], rate [N/m], nominal length [m], c [N/m], d [N*s/m]");
  } else {
    a.springTorque = b_.constant("kSpringTorque_" + n, r.springTorque, "N*m",
                                 "at the nominal angle, into the belt");
    a.springRate = b_.constant("kSpringRate_" + n, r.springRate, "N*m/rad");
    if (a.sticks)
      a.friction = b_.constant(
          "kFriction_" + n,
          call(Kernel::MakeFriction, {num(r.friction.loading), num(r.friction.unloading)}), "",
          "N*m loading, unloading");
  }
  if (t.stops)
    a.stops = b_.constant(
        "kStops_" + n,
        call(Kernel::MakeStops,
             {num(r.stops.min), num(r.stops.max), num(r.stops.stiffness), num(r.stops.damping)}),
        "", "lower and upper angle [rad], stiffness [N*m/rad], damping [N*m*s/rad^2]");
}

void TensionerEquations::states() {
  const int q = m_.coordinateCount;
  for (const ir::Tensioner& t : m_.tensioners) {
    ArmSlots& a = arm(t);
    a.angleState = b_.state("kArmAngle_" + t.name, t.coordinate, "rad",
                            t.name + " arm angle deviation", t.location);
    a.rateState = b_.state("kArmRate_" + t.name, q + t.coordinate, "rad/s",
                           t.name + " arm angle rate", t.location);
    if (t.internalState >= 0)
      a.damperState = b_.state("kDamperForce_" + t.name, t.internalState, "N",
                               t.name + " damper force", t.location);
  }
}

void TensionerEquations::modes() {
  for (const ir::Tensioner& t : m_.tensioners) {
    ArmSlots& a = arm(t);
    if (a.sticks)
      a.armMode =
          b_.slot("armMode_" + t.name, Type::ArmMode, Storage::Mode, "", "stuck or sliding");
    if (t.stops)
      a.stopMode =
          b_.slot("stopMode_" + t.name, Type::StopMode, Storage::Mode, "", "free or at a stop");
    if (a.hydraulic)
      a.valveMode = b_.slot("valveMode_" + t.name, Type::ValveMode, Storage::Mode, "",
                            "check valve open or closed");
  }
}

void TensionerEquations::kinematics() {
  for (const ir::Tensioner& t : m_.tensioners) {
    ArmSlots& a = arm(t);
    a.angle = b_.kinematic("angle_" + t.name, armAngleNow(a), "rad",
                           t.name + ": the arm places " + pulley(t.pulley).name);
    a.rate = b_.kinematic("rate_" + t.name, ref(a.rateState), "rad/s");
    a.direction = b_.kinematic("direction_" + t.name,
                               call(Kernel::Rotated, {ref(a.nominalDirection), ref(a.angleState)}));
    a.position = b_.kinematic(
        "position_" + t.name,
        call(Kernel::ArmPositionOf, {ref(a.pivot), ref(a.armLength), ref(a.direction)}));
    slots(pulley(t.pulley)).armPosition = a.position;
    slots(pulley(t.pulley)).armRate = a.rate;
  }
}

void TensionerEquations::torques() {
  for (const ir::Tensioner& t : m_.tensioners) armTorques(t);
}

void TensionerEquations::armTorques(const ir::Tensioner& t) {
  ArmSlots& a = arm(t);
  const ir::Pulley& p = pulley(t.pulley);
  const std::size_t leaving = spanIndexOf(p, false), arriving = spanIndexOf(p, true);
  const std::string& n = t.name;
  // Through the pulley's centre the spans act by their hub share, less the
  // centrifugal tension the wrapped belt carries itself (physics.md §2): the
  // force the reported hub load is made of.
  const auto share = [&](std::size_t span) {
    return call(Kernel::HubShare, {force(span), ref(c_.centrifugal)});
  };
  a.belt = b_.kinematic(
      "belt_" + n,
      call(Kernel::ArmBeltTorque,
           {call(Kernel::PositionPerAngle, {ref(a.position)}), share(leaving),
            call(Kernel::PartialsByLeavingCenter, {ref(spans_[leaving].partials)}), share(arriving),
            call(Kernel::PartialsByArrivingCenter, {ref(spans_[arriving].partials)})}),
      "N*m", n + ": torques on the arm", t.location);
  // The static equilibrium is sought without the stops (analysis.hpp).
  NodeId stop = num(0.0);
  if (t.stops) {
    a.stop = b_.kinematic("stop_" + n,
                          b_.select(isStatic(), num(0.0),
                                    call(Kernel::StopTorque, {ref(a.stops), ref(a.stopMode),
                                                              ref(a.angle), ref(a.rate)})),
                          "N*m");
    stop = ref(a.stop);
  }
  if (a.hydraulic) {
    a.strutGeometry = b_.kinematic(
        "strut_" + n, call(Kernel::StrutGeometryOf, {ref(a.pivot), ref(a.strutAttachment),
                                                     ref(a.direction), ref(a.strutAnchor)}));
    a.strutForce =
        b_.kinematic("strutForce_" + n,
                     call(Kernel::StrutSpringForce,
                          {ref(a.strut), call(Kernel::StrutLength, {ref(a.strutGeometry)})}),
                     "N");
    a.hydraulicForce = b_.kinematic("hydraulicForce_" + n, ref(a.damperState), "N");
    a.spring = b_.kinematic(
        "spring_" + n,
        call(Kernel::StrutTorque, {ref(a.strutForce), ref(a.hydraulicForce),
                                   call(Kernel::StrutLengthPerAngle, {ref(a.strutGeometry)})}),
        "N*m");
  } else {
    a.spring = b_.kinematic(
        "spring_" + n,
        call(Kernel::SpringTorque, {ref(a.springTorque), ref(a.springRate), ref(a.intoBelt),
                                    ref(a.angle), ref(a.nominalAngle)}),
        "N*m");
  }
  a.other =
      b_.kinematic("other_" + n, call(Kernel::ArmOtherTorque, {ref(a.belt), ref(a.spring), stop}),
                   "N*m", "all torques on the arm but friction");
}

NodeId TensionerEquations::armAngleNow(const ArmSlots& a) {
  return call(Kernel::Add, {ref(a.nominalAngle), ref(a.angleState)});
}

NodeId TensionerEquations::strutRate(const ArmSlots& a) {
  return call(Kernel::Multiply,
              {call(Kernel::StrutLengthPerAngle, {ref(a.strutGeometry)}), ref(a.rate)});
}

void TensionerEquations::rhs(Block& r) {
  for (const ir::Tensioner& t : m_.tensioners) {
    const ArmSlots& a = arm(t);
    b_.derivative(r, a.angleState, ref(a.rateState),
                  t.name + ": J d2(angle)/dt2 = belt + " +
                      (a.hydraulic ? "strut + stop"
                       : a.sticks  ? "spring + stop + friction"
                                   : "spring + stop (no friction: it slides freely)"),
                  t.location);
    const NodeId free =
        call(Kernel::CoordinateAcceleration, {ref(a.inertia), ref(a.other), num(0.0)});
    if (!a.sticks) b_.derivative(r, a.rateState, free);
    if (a.hydraulic) {
      // eqs (11)-(12): the damper force through the check valve
      b_.derivative(
          r, a.damperState,
          b_.select(isStatic(), num(0.0),
                    call(Kernel::HydraulicForceRate,
                         {ref(a.strut), ref(a.valveMode), ref(a.hydraulicForce), strutRate(a)})),
          "eqs (11)-(12): the damper force through the check valve");
    } else if (a.sticks) {
      b_.derivative(
          r, a.rateState,
          b_.select(isStatic(), free,
                    call(Kernel::FrictionArmAcceleration,
                         {ref(a.armMode), ref(a.inertia), ref(a.other),
                          call(Kernel::FrictionTorque, {ref(a.friction), ref(a.armMode),
                                                        ref(a.intoBelt), ref(a.other)})})));
    }
  }
}

void TensionerEquations::guards() {
  for (const ir::Tensioner& t : m_.tensioners) armGuards(t);
}

void TensionerEquations::armGuards(const ir::Tensioner& t) {
  const ArmSlots& a = arm(t);
  const std::string& n = t.name;
  if (a.hydraulic) {
    Guard& g =
        guard("kGuard_" + n + "_Valve",
              call(Kernel::ValveGuard, {ref(a.valveMode), ref(a.hydraulicForce), strutRate(a)}),
              call(Kernel::ValveGuardName, {b_.text(n), ref(a.valveMode)}), t.location);
    b_.set(g.onSwitch, a.valveMode, call(Kernel::SwitchValve, {ref(a.valveMode)}));
    b_.set(g.onSwitch, a.damperState,
           call(Kernel::DamperAfterSwitch, {ref(a.valveMode), ref(a.damperState)}));
  } else if (a.sticks) {
    for (int side = 0; side < 2; ++side) {
      Guard& g = guard("kGuard_" + n + "_Friction" + std::to_string(side),
                       call(Kernel::FrictionGuard, {ref(a.friction), ref(a.armMode), integer(side),
                                                    ref(a.intoBelt), ref(a.rate), ref(a.other)}),
                       call(Kernel::FrictionGuardName, {b_.text(n), ref(a.armMode), integer(side)}),
                       t.location);
      // Stuck: it breaks loose; sliding: it came to rest (and sticks or
      // slides back, after the switches).
      b_.set(g.onSwitch, a.rateState,
             call(Kernel::FrictionRateAfterSwitch, {ref(a.armMode), ref(a.rateState)}));
      b_.set(g.onSwitch, a.armMode,
             call(Kernel::FrictionModeAfterSwitch, {ref(a.armMode), integer(side)}));
    }
  }
  if (t.stops) {
    for (int side = 0; side < 2; ++side) {
      Guard& g = guard(
          "kGuard_" + n + "_Stop" + std::to_string(side),
          call(Kernel::StopGuard, {ref(a.stops), ref(a.stopMode), integer(side), ref(a.angle)}),
          call(Kernel::StopGuardName, {b_.text(n), ref(a.stopMode), integer(side)}), t.location);
      b_.set(g.onSwitch, a.stopMode, call(Kernel::SwitchStop, {ref(a.stopMode), integer(side)}));
    }
  }
  const ir::Pulley& own = pulley(t.pulley);
  for (const int o : t.contacts) {
    Guard& g = guard(
        "kGuard_" + own.name + "_Touches_" + pulley(o).name,
        call(Kernel::ContactGuard,
             {call(Kernel::PositionCenter, {ref(a.position)}), center(o),
              call(Kernel::Add, {ref(slots(own).radius), ref(slots(pulley(o)).radius)})}),
        call(Kernel::ContactGuardName, {b_.text(own.name), b_.text(pulley(o).name)}), t.location);
    g.halts = true;
    b_.set(g.onSwitch, p_.halt,
           located(t.location, call(Kernel::ContactMessage,
                                    {b_.text(n), b_.text(own.name), b_.text(pulley(o).name),
                                     armAngleNow(a), ref(p_.time)})));
  }
  for (const ir::Tensioner::Clearance& c : t.clearances) {
    const ir::Span& s = span(c.span);
    const SpanSlots& sp = spans_[static_cast<std::size_t>(c.span)];
    const ir::Pulley& other = pulley(c.pulley);
    // The span's start (eq. 1) from its leaving centre and signed radius,
    // its direction and length: the current ones where an end moves, the
    // nominal ones between fixed centres.
    const NodeId unit = sp.moves
                            ? call(Kernel::PartialsUnit, {ref(sp.partials)})
                            : call(Kernel::MakePoint, {ref(sp.directionX), ref(sp.directionY)});
    const NodeId length = sp.moves ? call(Kernel::PartialsLength, {ref(sp.partials)})
                                   : call(Kernel::SpanLength, {ref(sp.parameters)});
    Guard& g = guard(
        "kGuard_" + spanId(s) + "_Touches_" + other.name,
        call(Kernel::ClearanceGuard, {center(s.from), ref(slots(pulley(s.from)).signedRadius), unit,
                                      length, center(c.pulley), ref(slots(other).radius)}),
        call(Kernel::ClearanceGuardName, {b_.text(s.name), b_.text(other.name)}), t.location);
    g.halts = true;
    const NodeId message =
        c.otherTensioner < 0
            ? call(Kernel::ClearanceMessage,
                   {b_.text(n), b_.text(s.name), b_.text(other.name), armAngleNow(a), ref(p_.time)})
            : call(Kernel::ClearanceMessageOfTwo,
                   {b_.text(n), b_.text(s.name), b_.text(other.name), armAngleNow(a), ref(p_.time),
                    b_.text(m_.tensioners[static_cast<std::size_t>(c.otherTensioner)].name)});
    b_.set(g.onSwitch, p_.halt, located(t.location, message));
  }
}

// An arm that came to rest sticks only if friction can hold it.
void TensionerEquations::afterSwitch() {
  Block& after = p_.afterSwitch;
  bool sticking = false;
  for (const ArmSlots& a : arms_) sticking = sticking || a.sticks;
  if (!sticking) return;
  b_.compute(after);
  for (const ArmSlots& a : arms_)
    if (a.sticks)
      b_.set(after, a.armMode,
             call(Kernel::ArmModeAtRest, {ref(a.armMode), ref(a.rateState), ref(a.friction),
                                          ref(a.intoBelt), ref(a.other)}));
}

void TensionerEquations::resetStops(Block& r) {
  for (const ir::Tensioner& t : m_.tensioners) {
    const ArmSlots& a = arm(t);
    if (t.stops) b_.set(r, a.stopMode, call(Kernel::StopModeOf, {ref(a.stops), armAngleNow(a)}));
  }
}

void TensionerEquations::resetModes(Block& r) {
  bool moded = false;
  for (const ArmSlots& a : arms_) moded = moded || a.hydraulic || a.sticks;
  if (!moded) return;
  b_.compute(r);
  for (const ArmSlots& a : arms_) {
    if (a.hydraulic)
      b_.set(r, a.valveMode, call(Kernel::ValveModeOf, {ref(a.hydraulicForce), strutRate(a)}));
    else if (a.sticks)
      b_.set(
          r, a.armMode,
          call(Kernel::ModeOfRate, {ref(a.friction), ref(a.intoBelt), ref(a.rate), ref(a.other)}));
  }
}

void TensionerEquations::outputs() {
  for (const ir::Tensioner& t : m_.tensioners) {
    const ArmSlots& a = arm(t);
    output(t.name + ".angle", "deg", kDegrees, rt::Statistic::MeanAmplitude, ref(a.angle));
    output(t.name + ".displacement", "mm", 1e3, rt::Statistic::Amplitude,
           call(Kernel::ArmDisplacement,
                {ref(a.armLength), ref(a.intoBelt), ref(a.angle), ref(a.nominalAngle)}));
    output(t.name + ".belt_torque", "N*m", 1.0, rt::Statistic::MinMax, ref(a.belt));
    if (a.hydraulic)
      output(t.name + ".strut_force", "N", 1.0, rt::Statistic::MinMax,
             call(Kernel::Add, {ref(a.strutForce), ref(a.hydraulicForce)}));
    else  // a frictionless arm is never locked
      output(t.name + ".locked", "1", 1.0, rt::Statistic::Fraction,
             a.sticks ? call(Kernel::LockedFraction, {ref(a.armMode)}) : num(0.0));
  }
}

void TensionerEquations::energy(Block& e, SlotId sum) {
  for (const ir::Tensioner& t : m_.tensioners) {
    const ArmSlots& a = arm(t);
    b_.accumulate(e, sum, kinetic(a.inertia, ref(a.rate)));
    if (t.stops)
      b_.accumulate(e, sum,
                    call(Kernel::StopEnergy, {ref(a.stops), ref(a.stopMode), ref(a.angle)}));
    if (a.hydraulic)
      b_.accumulate(e, sum,
                    call(Kernel::Add,
                         {call(Kernel::StrutSpringEnergy,
                               {ref(a.strut), call(Kernel::StrutLength, {ref(a.strutGeometry)})}),
                          call(Kernel::HydraulicEnergy,
                               {ref(a.strut), ref(a.valveMode), ref(a.hydraulicForce)})}));
    else
      b_.accumulate(
          e, sum,
          call(Kernel::SpringEnergy, {ref(a.springTorque), ref(a.springRate), ref(a.intoBelt),
                                      ref(a.angle), ref(a.nominalAngle)}));
  }
}

void TensionerEquations::dissipation(Block& d, SlotId sum) {
  for (const ir::Tensioner& t : m_.tensioners) {
    const ArmSlots& a = arm(t);
    if (t.stops)
      b_.accumulate(d, sum,
                    call(Kernel::StopDissipation,
                         {ref(a.stops), ref(a.stopMode), ref(a.angle), ref(a.rate)}));
    if (a.hydraulic)
      b_.accumulate(d, sum,
                    call(Kernel::HydraulicDissipation,
                         {ref(a.strut), ref(a.valveMode), ref(a.hydraulicForce)}));
    else if (a.sticks)
      b_.accumulate(
          d, sum,
          call(Kernel::FrictionDissipation, {ref(a.friction), ref(a.armMode), ref(a.rate)}));
  }
}

// Why the state is not a position the drive can take (tensioner.hpp).
void TensionerEquations::infeasibility() {
  if (m_.tensioners.empty()) return;
  Block& f = p_.infeasibility;
  b_.compute(f);
  for (const ir::Tensioner& t : m_.tensioners) {
    const ArmSlots& a = arm(t);
    const ir::Pulley& own = pulley(t.pulley);
    const auto disc = [&](const ir::Pulley& p) {
      return call(Kernel::MakePulleyDisc, {b_.text(p.name), center(p), ref(slots(p).radius)});
    };
    std::vector<NodeId> others;
    for (const ir::Pulley& p : m_.pulleys)
      if (&p != &own) others.push_back(disc(p));
    const NodeId list = b_.list(Type::PulleyDiscList, std::move(others));
    b_.returnIfAny(
        f, located(t.location,
                   t.stops ? call(Kernel::ArmInfeasibility,
                                  {b_.text(t.name), ref(a.stops), ref(a.angle), disc(own), list})
                           : call(Kernel::ArmInfeasibilityWithoutStops,
                                  {b_.text(t.name), ref(a.angle), disc(own), list})));
  }
}

}  // namespace beltc::eq

// The equations of a drive (equations.hpp): the driver, which builds the
// model functions' blocks in order, with the belt's own parts (the crank and
// its excitation, the pulleys, the spans) and the elements' parts
// (compiler/elements/*_equations.cpp) each in its place.
#include "beltc/runtime/format.hpp"
#include "compiler/drive_parts.hpp"
#include "compiler/elements/equations.hpp"

namespace beltc::eq {

std::string spanId(const ir::Span& s) {
  const std::size_t arrow = s.name.find("->");
  return s.name.substr(0, arrow) + "__" + s.name.substr(arrow + 2);
}

std::size_t DrivePart::spanIndexOf(const ir::Pulley& p, bool arriving) const {
  const int i = static_cast<int>(index(p));
  for (std::size_t k = 0; k < m_.spans.size(); ++k)
    if ((arriving ? m_.spans[k].to : m_.spans[k].from) == i) return k;
  return 0;
}

NodeId DrivePart::force(std::size_t span) {
  return call(Kernel::SpanForce, {ref(spans_[span].mode), ref(spans_[span].tension)});
}

NodeId DrivePart::center(const ir::Pulley& p) {
  if (p.tensioner < 0) return ref(slots(p).center);
  return call(Kernel::PositionCenter, {ref(slots(p).armPosition)});
}

NodeId DrivePart::kinetic(SlotId inertia, NodeId rate) {
  return call(
      Kernel::Multiply,
      {call(Kernel::Multiply, {call(Kernel::Multiply, {num(0.5), ref(inertia)}), rate}), rate});
}

NodeId DrivePart::located(const Location& element, NodeId message) {
  return call(Kernel::Located,
              {ref(p_.sources), integer(sourceIndex(c_.elements, element)), message});
}

void DrivePart::coordinateSource(int coordinate, const Location& location) {
  p_.coordinateSources.resize(static_cast<std::size_t>(m_.coordinateCount), -1);
  p_.coordinateSources[static_cast<std::size_t>(coordinate)] = sourceIndex(c_.elements, location);
}

Guard& DrivePart::guard(std::string name, NodeId value, NodeId label, Location source) {
  Guard g;
  g.name = std::move(name);
  g.value = value;
  g.label = label;
  g.source = source;
  p_.guards.push_back(std::move(g));
  return p_.guards.back();
}

void DrivePart::output(std::string name, std::string unit, double scale, rt::Statistic statistic,
                       NodeId value, std::string whenZero) {
  b_.output(p_.outputs, {std::move(name), std::move(unit), scale, statistic, std::move(whenZero)},
            value);
}

NodeId DrivePart::realList(const std::vector<double>& values) {
  std::vector<NodeId> items;
  for (const double v : values) items.push_back(num(v));
  return b_.list(Type::RealList, std::move(items));
}

namespace {

class DriveEquations : public DrivePart {
 public:
  DriveEquations(DriveContext& c, ExcitationEquations& excitation, TensionerEquations& arms)
      : DrivePart(c), excitation_(excitation), arms_(arms) {}

  Program build() {
    p_.name = m_.name;
    p_.coordinateCount = m_.coordinateCount;
    p_.stateSize = static_cast<int>(m_.stateLayout.size());
    p_.coordinateNames = coordinateNames(m_);
    specialSlots();
    sourceTable();
    constants();
    states();
    modes();
    operatingPoint();
    kinematics();
    rhs();
    guards();
    arms_.afterSwitch();
    reset();
    outputs();
    energy();
    dissipation();
    arms_.infeasibility();
    return std::move(p_);
  }

 private:
  const ir::Tensioner& armOf(const ir::Pulley& p) const {
    return m_.tensioners[static_cast<std::size_t>(p.tensioner)];
  }

  // ----------------------------------------------------------- slots

  void specialSlots() {
    p_.time = b_.slot("t", Type::Real, Storage::Time, "s", "time");
    p_.crankSpeed = b_.slot("crankSpeed_", Type::Real, Storage::Parameter, "rad/s",
                            "the analysis' engine speed");
    // What the static equilibrium leaves out, said for the elements this drive has.
    bool loads = false;
    for (const ir::Pulley& p : m_.pulleys)
      loads = loads || p.load.kind == ir::LoadTorque::Kind::OverTime ||
              p.load.kind == ir::LoadTorque::Kind::OverAngle;
    std::string what = "static equilibrium: crank frozen at its t = 0 position";
    if (loads) what += ", loads at their mean";
    for (const std::string& omitted : arms_.staticOmissions()) what += ", " + omitted;
    p_.staticMode = b_.slot("static_", Type::Flag, Storage::Parameter, "", what);
    if (arms_.halts())
      p_.halt = b_.slot("halt_", Type::Text, Storage::Mode, "",
                        "set by a contact or clearance guard: the run ends there");
  }

  // Where the drive file declares each element, for run-time messages: each
  // line counted from the previous entry's (sources.hpp).
  void sourceTable() {
    c_.elements = sourceElements(m_);
    std::vector<NodeId> entries;
    int line = 0;
    for (const SourceElement& e : c_.elements) {
      entries.push_back(
          call(Kernel::MakeSourcePosition,
               {b_.text(e.label), integer(e.location.line - line), integer(e.location.column)}));
      line = e.location.line;
    }
    const SlotId positions =
        b_.constant("kSourcePositions", b_.list(Type::SourcePositionList, std::move(entries)), "",
                    "where the drive file declares each element: its line counted from the "
                    "previous entry's, its column (run-time messages name them)");
    p_.sources = b_.constant(
        "kSources", call(Kernel::MakeSourceTable, {b_.text(m_.sourceFile), ref(positions)}));
    for (const ir::Pulley& p : m_.pulleys)
      if (p.coordinate >= 0) coordinateSource(p.coordinate, p.location);
    arms_.coordinateSources();
  }

  bool nextToAMovingSpan(const ir::Pulley& p) const {
    const int i = static_cast<int>(index(p));
    for (const ir::Span& s : m_.spans)
      if ((s.from == i || s.to == i) && moves(s)) return true;
    return arms_.guardsSpanLeaving(i);
  }
  bool moves(const ir::Span& s) const {
    return pulley(s.from).tensioner >= 0 || pulley(s.to).tensioner >= 0;
  }

  void constants() {
    const ir::Belt& belt = m_.belt;
    massPerLength_ = b_.constant("kMassPerLength", belt.massPerLength, "kg/m", "belt " + belt.name);
    cycleAngle_ =
        b_.constant("kCycleAngle", m_.cycleAngle, "rad", "crank rotation per engine cycle");
    spans_.resize(m_.spans.size());
    for (std::size_t k = 0; k < m_.spans.size(); ++k) spanConstants(k);
    pulleys_.resize(m_.pulleys.size());
    for (const ir::Pulley& p : m_.pulleys) pulleyConstants(p);
    arms_.constants();
    excitation_.constants(cycleAngle_);
  }

  void spanConstants(std::size_t k) {
    const ir::Span& s = m_.spans[k];
    const ir::Belt& belt = m_.belt;
    SpanSlots& sp = spans_[k];
    const std::string id = spanId(s);
    sp.moves = moves(s);
    sp.parameters = b_.constant(
        "kParameters_" + id,
        call(Kernel::SpanParametersOf,
             {num(belt.tension), num(belt.stiffness), num(belt.damping), num(s.length)}),
        "", "span " + s.name + ": F_0 [N], EA [N], DA [N*s], l_0 [m]", s.location);
    const rt::SpanReference reference = runtimeSpanReference(s);
    if (sp.moves) {
      sp.reference = b_.constant(
          "kReference_" + id,
          call(Kernel::MakeSpanReference,
               {call(Kernel::SpanLength, {ref(sp.parameters)}), num(reference.direction),
                call(Kernel::MakePoint, {num(reference.unit.x), num(reference.unit.y)})}),
          "", "its nominal geometry (an end moves)");
    } else {
      sp.directionX =
          b_.constant("kDirectionX_" + id, reference.unit.x, "", "its unit vector of belt travel");
      sp.directionY = b_.constant("kDirectionY_" + id, reference.unit.y);
    }
  }

  void pulleyConstants(const ir::Pulley& p) {
    PulleySlots& s = slots(p);
    std::string what = "pulley " + p.name + ": " + (p.side == ir::Side::Inner ? "inner" : "back") +
                       " side, turns " + (p.rotationSense > 0 ? "counter-clockwise" : "clockwise");
    if (p.prescribed) what += ", driven";
    if (p.tensioner >= 0) what += ", on the arm of " + armOf(p).name;
    s.radius = b_.constant("kRadius_" + p.name, p.radius, "m", what, p.location);
    // Where a span moves, eqs (1)-(3) need the signed radius and the fixed
    // centre; so do the clearance guards, at the pulley a guarded span leaves.
    if (nextToAMovingSpan(p))
      s.signedRadius = b_.constant("kSignedRadius_" + p.name, p.rotationSense * p.radius, "m",
                                   "sense of rotation times radius");
    // Fixed centres enter where arms move: the moving spans and the check for
    // pulleys an arm would run into.
    if (p.tensioner < 0 && !m_.tensioners.empty())
      s.center = b_.constant("kCenter_" + p.name,
                             call(Kernel::MakePoint, {num(p.center.x), num(p.center.y)}), "m");
    if (p.prescribed) return;
    s.inertia = b_.constant("kInertia_" + p.name, p.inertia, "kg*m^2");
    const ir::LoadTorque& l = p.load;
    const bool table = l.kind == ir::LoadTorque::Kind::OverTime ||
                       l.kind == ir::LoadTorque::Kind::OverAngle ||
                       l.kind == ir::LoadTorque::Kind::OverSpeed;
    const int kind = static_cast<int>(l.kind);  // ir and rt list the kinds alike
    NodeId keys, values;
    if (table) {
      keys = ref(b_.constant("kLoadKeys_" + p.name, realList(l.table.keys),
                             l.kind == ir::LoadTorque::Kind::OverTime    ? "s"
                             : l.kind == ir::LoadTorque::Kind::OverAngle ? "rad"
                                                                         : "rad/s"));
      values = ref(b_.constant("kLoadValues_" + p.name, realList(l.table.values), "N*m"));
    } else {
      keys = b_.list(Type::RealList, {});
      values = b_.list(Type::RealList, {});
    }
    s.load = b_.constant(
        "kLoad_" + p.name,
        call(Kernel::MakeLoadTorque,
             {b_.number(kind, Type::LoadKind), num(table ? 0.0 : l.constant), keys, values}),
        "N*m", "its load torque");
  }

  void states() {
    const int q = m_.coordinateCount;
    for (const ir::Pulley& p : m_.pulleys) {
      if (p.coordinate < 0) continue;
      slots(p).angle = b_.state("kAngle_" + p.name, p.coordinate, "rad",
                                p.name + " rotation deviation", p.location);
      slots(p).rate = b_.state("kRate_" + p.name, q + p.coordinate, "rad/s",
                               p.name + " rotation rate", p.location);
    }
    arms_.states();
  }

  void modes() {
    for (std::size_t k = 0; k < m_.spans.size(); ++k)
      spans_[k].mode = b_.slot("mode_" + spanId(span(static_cast<int>(k))), Type::SpanMode,
                               Storage::Mode, "", "taut or slack");
    arms_.modes();
  }

  // ------------------------------------------------------ operating point

  void operatingPoint() {
    Block& op = p_.operatingPoint;
    const ir::Pulley& crank = pulley(m_.crank);
    beltSpeed_ = b_.slot("beltSpeed_", Type::Real, Storage::Parameter, "m/s", "belt speed");
    b_.set(op, beltSpeed_, call(Kernel::Multiply, {ref(slots(crank).radius), ref(p_.crankSpeed)}));
    for (const ir::Pulley& p : m_.pulleys) {
      PulleySlots& s = slots(p);
      s.nominalSpeed = b_.slot("nominalSpeed_" + p.name, Type::Real, Storage::Parameter, "rad/s",
                               "nominal speed of " + p.name);
      b_.set(op, s.nominalSpeed, call(Kernel::Divide, {ref(beltSpeed_), ref(s.radius)}));
    }
    excitation_.operatingPoint(op);
  }

  // ---------------------------------------------------------- kinematics

  void kinematics() {
    crank_ = b_.kinematic("crank", excitation_.crankMotion(), "rad, rad/s",
                          "the crank's deviation from uniform rotation");
    for (const ir::Pulley& p : m_.pulleys) {
      PulleySlots& s = slots(p);
      const NodeId angle = p.prescribed ? call(Kernel::CrankAngle, {ref(crank_)}) : ref(s.angle);
      const NodeId rate = p.prescribed ? call(Kernel::CrankRate, {ref(crank_)}) : ref(s.rate);
      s.u = b_.kinematic("u_" + p.name, call(Kernel::Multiply, {ref(s.radius), angle}), "m",
                         "belt displacement at " + p.name + ": u = r * rotation deviation");
      s.du = b_.kinematic("du_" + p.name, call(Kernel::Multiply, {ref(s.radius), rate}), "m/s");
    }
    arms_.kinematics();
    for (std::size_t k = 0; k < m_.spans.size(); ++k) spanKinematics(k);
    arms_.torques();
  }

  // d(stretch)/d(centre) times the centre's velocity, for an end on an arm.
  NodeId plusCenterVelocity(NodeId sum, SlotId partials, const ir::Pulley& p, bool leaving) {
    if (p.tensioner < 0) return sum;
    const PulleySlots& s = slots(p);
    const NodeId byCenter =
        call(leaving ? Kernel::PartialsByLeavingCenter : Kernel::PartialsByArrivingCenter,
             {ref(partials)});
    const NodeId perAngle = call(Kernel::PositionPerAngle, {ref(s.armPosition)});
    for (const Kernel axis : {Kernel::PointX, Kernel::PointY}) {
      const NodeId velocity = call(Kernel::Multiply, {call(axis, {perAngle}), ref(s.armRate)});
      sum = call(Kernel::Add, {sum, call(Kernel::Multiply, {call(axis, {byCenter}), velocity})});
    }
    return sum;
  }

  // Eqs (3) and (6). Between fixed centres eq. (3) reduces to stretch =
  // u_arrive - u_leave; where an end moves with an arm, the geometry and its
  // derivatives are evaluated (geometry.hpp).
  void spanKinematics(std::size_t k) {
    const ir::Span& s = m_.spans[k];
    SpanSlots& sp = spans_[k];
    const ir::Pulley& from = pulley(s.from);
    const ir::Pulley& to = pulley(s.to);
    const std::string id = spanId(s);
    const std::string what = s.name + ": stretch (eq. 3), its rate and the tension (eq. 6)";
    if (!sp.moves) {
      sp.stretch = b_.kinematic("stretch_" + id,
                                call(Kernel::Subtract, {ref(slots(to).u), ref(slots(from).u)}), "m",
                                what, s.location);
      sp.stretchRate =
          b_.kinematic("stretchRate_" + id,
                       call(Kernel::Subtract, {ref(slots(to).du), ref(slots(from).du)}), "m/s");
    } else {
      sp.partials = b_.kinematic("partials_" + id,
                                 call(Kernel::SpanStretchPartials,
                                      {center(from), center(to), ref(slots(from).signedRadius),
                                       ref(slots(to).signedRadius), ref(sp.reference),
                                       ref(slots(from).u), ref(slots(to).u)}),
                                 "", what + "; an end moves with an arm", s.location);
      sp.stretch =
          b_.kinematic("stretch_" + id, call(Kernel::PartialsStretch, {ref(sp.partials)}), "m");
      NodeId rate =
          call(Kernel::Add,
               {call(Kernel::Multiply,
                     {call(Kernel::PartialsByLeaving, {ref(sp.partials)}), ref(slots(from).du)}),
                call(Kernel::Multiply,
                     {call(Kernel::PartialsByArriving, {ref(sp.partials)}), ref(slots(to).du)})});
      rate = plusCenterVelocity(rate, sp.partials, from, true);
      rate = plusCenterVelocity(rate, sp.partials, to, false);
      sp.stretchRate = b_.kinematic("stretchRate_" + id, rate, "m/s");
    }
    sp.tension = b_.kinematic(
        "tension_" + id,
        call(Kernel::SpanTension, {ref(sp.parameters), ref(sp.stretch), ref(sp.stretchRate)}), "N");
  }

  // ---------------------------------------------------------------- rhs

  void rhs() {
    Block& r = p_.rhs;
    b_.compute(r);
    for (const ir::Pulley& p : m_.pulleys) {
      if (p.prescribed) continue;
      const PulleySlots& s = slots(p);
      const std::size_t leaving = spanIndexOf(p, false), arriving = spanIndexOf(p, true);
      b_.derivative(r, s.angle, ref(s.rate),
                    p.name + ": J dw/dt = Q - M_load, Q = r (F_leave - F_arrive)", p.location);
      // A load over the pulley's own speed is taken at it (in the static
      // equilibrium, with the rates zero, at the nominal speed); the others at
      // the time and the absolute angle, or at their mean.
      const NodeId load =
          p.load.kind == ir::LoadTorque::Kind::OverSpeed
              ? call(Kernel::LoadAtSpeed,
                     {ref(s.load), call(Kernel::Add, {ref(s.nominalSpeed), ref(s.rate)})})
              : b_.select(isStatic(), call(Kernel::LoadMean, {ref(s.load)}),
                          call(Kernel::LoadAt,
                               {ref(s.load), ref(p_.time),
                                call(Kernel::Add,
                                     {call(Kernel::Multiply, {ref(s.nominalSpeed), ref(p_.time)}),
                                      ref(s.angle)})}));
      b_.derivative(r, s.rate,
                    call(Kernel::CoordinateAcceleration,
                         {ref(s.inertia),
                          call(Kernel::BeltTorque, {ref(s.radius), force(leaving), num(-1.0),
                                                    force(arriving), num(1.0)}),
                          load}));
    }
    arms_.rhs(r);
  }

  // -------------------------------------------------------------- guards

  void guards() {
    // Eq. (6): each span goes slack when its tension falls through zero and
    // becomes taut again when it rises through zero.
    for (std::size_t k = 0; k < m_.spans.size(); ++k) {
      const ir::Span& s = m_.spans[k];
      const SpanSlots& sp = spans_[k];
      Guard& g =
          guard("kGuard_" + spanId(s), call(Kernel::SpanGuard, {ref(sp.mode), ref(sp.tension)}),
                call(Kernel::SpanGuardName, {b_.text(s.name), ref(sp.mode)}), s.location);
      b_.set(g.onSwitch, sp.mode, call(Kernel::OtherSpanMode, {ref(sp.mode)}));
    }
    arms_.guards();
  }

  // The modes from the state: stops from the angles, then the spans from
  // their tensions, then the arms with the span modes just set.
  void reset() {
    Block& r = p_.reset;
    if (p_.halt >= 0) b_.set(r, p_.halt, b_.text(""));
    arms_.resetStops(r);
    b_.compute(r);
    for (const SpanSlots& sp : spans_)
      b_.set(r, sp.mode, call(Kernel::SpanModeOf, {ref(sp.tension)}));
    arms_.resetModes(r);
  }

  // ------------------------------------------------------------- outputs

  // The unit vector of a span's belt travel: the current one where an end
  // moves, else the nominal one.
  std::pair<NodeId, NodeId> direction(std::size_t span) {
    const SpanSlots& sp = spans_[span];
    if (!sp.moves) return {ref(sp.directionX), ref(sp.directionY)};
    return {call(Kernel::PointX, {call(Kernel::PartialsUnit, {ref(sp.partials)})}),
            call(Kernel::PointY, {call(Kernel::PartialsUnit, {ref(sp.partials)})})};
  }

  void outputs() {
    b_.compute(p_.outputs);
    const ir::Pulley& crank = pulley(m_.crank);
    output(crank.name + ".angle", "deg", kDegrees, rt::Statistic::None,
           call(Kernel::Add, {call(Kernel::Multiply, {ref(p_.crankSpeed), ref(p_.time)}),
                              call(Kernel::CrankAngle, {ref(crank_)})}));
    for (const ir::Pulley& p : m_.pulleys) {
      const NodeId rate =
          p.prescribed ? call(Kernel::CrankRate, {ref(crank_)}) : ref(slots(p).rate);
      output(p.name + ".speed", "rpm", kRpm, rt::Statistic::Irregularity,
             call(Kernel::Add, {ref(slots(p).nominalSpeed), rate}));
    }
    for (std::size_t k = 0; k < m_.spans.size(); ++k)
      output(m_.spans[k].name + ".force", "N", 1.0, rt::Statistic::MinMeanMax, force(k),
             "the span " + m_.spans[k].name + " is slack throughout the recording");
    const SlotId centrifugal =
        b_.slot("centrifugal", Type::Real, Storage::Local, "N", "m' v^2, carried by the belt");
    b_.set(p_.outputs, centrifugal,
           call(Kernel::Multiply,
                {call(Kernel::Multiply, {ref(massPerLength_), ref(beltSpeed_)}), ref(beltSpeed_)}));
    for (const ir::Pulley& p : m_.pulleys) {
      const std::size_t in = spanIndexOf(p, true), out = spanIndexOf(p, false);
      const auto [inX, inY] = direction(in);
      const auto [outX, outY] = direction(out);
      output(p.name + ".hub_load", "N", 1.0, rt::Statistic::MinMax,
             call(Kernel::HubLoad, {force(in), inX, inY, force(out), outX, outY, ref(centrifugal)}),
             "the hub of " + p.name + " is unloaded throughout the recording");
    }
    arms_.outputs();
  }

  // --------------------------------------------------- energy and power

  // Energy of the deviation motion: kinetic energy plus the energy stored in
  // spans, springs, stops and struts (physics.md §9).
  void energy() {
    Block& e = p_.energy;
    const SlotId sum = b_.sum(e, "e", "J");
    for (const ir::Pulley& p : m_.pulleys)
      if (!p.prescribed) b_.accumulate(e, sum, kinetic(slots(p).inertia, ref(slots(p).rate)));
    for (const SpanSlots& sp : spans_)
      b_.accumulate(e, sum, call(Kernel::SpanStrainEnergy, {ref(sp.parameters), ref(sp.stretch)}));
    arms_.energy(e, sum);
  }

  // Power taken and not stored: span damping, stops, friction and dampers.
  void dissipation() {
    Block& d = p_.dissipation;
    const SlotId sum = b_.sum(d, "p", "W");
    for (const SpanSlots& sp : spans_)
      b_.accumulate(d, sum,
                    call(Kernel::SpanDissipation,
                         {ref(sp.parameters), ref(sp.mode), ref(sp.stretch), ref(sp.stretchRate)}));
    arms_.dissipation(d, sum);
  }

  ExcitationEquations& excitation_;
  TensionerEquations& arms_;
  SlotId massPerLength_ = -1, cycleAngle_ = -1, beltSpeed_ = -1;
  SlotId crank_ = -1;
};

}  // namespace

Program buildEquations(const ir::Model& model) {
  DriveContext context(model);
  ExcitationEquations excitation(context);
  TensionerEquations arms(context);
  return DriveEquations(context, excitation, arms).build();
}

}  // namespace beltc::eq

// The equations of a drive (equations.hpp), element by element: the crank
// and its excitation, pulleys, spans, tensioner arms (mechanical and
// hydraulic), in the order of the model functions' statements. This is the
// one place where an element's kernels are wired into the model's functions.
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "compiler/equation_builder.hpp"
#include "compiler/results.hpp"

namespace beltc::eq {

namespace {

constexpr double kDegrees = 180 / std::numbers::pi;
constexpr double kRpm = 30 / std::numbers::pi;

// "Crank->Alt" as an identifier: "Crank__Alt".
std::string spanId(const ir::Span& s) {
  const std::size_t arrow = s.name.find("->");
  return s.name.substr(0, arrow) + "__" + s.name.substr(arrow + 2);
}

std::string orderName(double order) {
  std::string s = rt::roundTrip(order);
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}

class DriveEquations {
 public:
  explicit DriveEquations(const ir::Model& model) : m_(model), b_(p_) {}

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
    afterSwitch();
    reset();
    outputs();
    energy();
    dissipation();
    infeasibility();
    return std::move(p_);
  }

 private:
  struct PulleySlots {
    SlotId radius = -1, signedRadius = -1, center = -1, inertia = -1, load = -1;
    SlotId nominalSpeed = -1, angle = -1, rate = -1;  // angle, rate: the state, if free
    SlotId u = -1, du = -1;
  };
  struct SpanSlots {
    bool moves = false;
    SlotId parameters = -1, directionX = -1, directionY = -1, reference = -1;
    SlotId mode = -1, partials = -1, stretch = -1, stretchRate = -1, tension = -1;
  };
  struct ArmSlots {
    bool hydraulic = false;
    SlotId pivot = -1, armLength = -1, nominalAngle = -1, nominalDirection = -1, inertia = -1,
           intoBelt = -1, strutAttachment = -1, strutAnchor = -1, strut = -1, springTorque = -1,
           springRate = -1, friction = -1, stops = -1;
    SlotId angleState = -1, rateState = -1, damperState = -1;
    SlotId armMode = -1, stopMode = -1, valveMode = -1;
    SlotId angle = -1, rate = -1, direction = -1, position = -1, belt = -1, stop = -1,
           strutGeometry = -1, strutForce = -1, hydraulicForce = -1, spring = -1, other = -1;
  };

  const ir::Pulley& pulley(int i) const { return m_.pulleys[static_cast<std::size_t>(i)]; }
  const ir::Span& span(int i) const { return m_.spans[static_cast<std::size_t>(i)]; }
  PulleySlots& slots(const ir::Pulley& p) { return pulleys_[index(p)]; }
  std::size_t index(const ir::Pulley& p) const {
    return static_cast<std::size_t>(&p - m_.pulleys.data());
  }
  const ir::Tensioner& armOf(const ir::Pulley& p) const {
    return m_.tensioners[static_cast<std::size_t>(p.tensioner)];
  }
  ArmSlots& arm(const ir::Tensioner& t) {
    return arms_[static_cast<std::size_t>(&t - m_.tensioners.data())];
  }
  std::size_t spanIndexOf(const ir::Pulley& p, bool arriving) const {
    const int i = static_cast<int>(index(p));
    for (std::size_t k = 0; k < m_.spans.size(); ++k)
      if ((arriving ? m_.spans[k].to : m_.spans[k].from) == i) return k;
    return 0;
  }

  NodeId ref(SlotId s) { return b_.ref(s); }
  NodeId num(double v) { return b_.number(v); }
  NodeId integer(int v) { return b_.number(v, Type::Integer); }
  NodeId isStatic() { return ref(p_.staticMode); }
  NodeId call(Kernel k, std::initializer_list<NodeId> args) { return b_.call(k, args); }
  // Eq. (6): the span's force, 0 while it is slack.
  NodeId force(std::size_t span) {
    return call(Kernel::SpanForce, {ref(spans_[span].mode), ref(spans_[span].tension)});
  }
  // The centre of a pulley: fixed, or where its arm has it.
  NodeId center(const ir::Pulley& p) {
    if (p.tensioner < 0) return ref(slots(p).center);
    return call(Kernel::PositionCenter, {ref(arm(armOf(p)).position)});
  }
  NodeId center(int p) { return center(pulley(p)); }
  // The angle of an arm as the messages give it: nominal plus deviation.
  NodeId armAngleNow(const ArmSlots& a) {
    return call(Kernel::Add, {ref(a.nominalAngle), ref(a.angleState)});
  }

  // ----------------------------------------------------------- slots

  void specialSlots() {
    p_.time = b_.slot("t", Type::Real, Storage::Time, "s", "time");
    p_.crankSpeed = b_.slot("crankSpeed_", Type::Real, Storage::Parameter, "rad/s",
                            "the analysis' engine speed");
    // What the static equilibrium leaves out, said for the elements this drive has.
    bool loads = false, friction = false, valves = false, stops = false;
    for (const ir::Pulley& p : m_.pulleys)
      loads = loads || p.load.kind == ir::LoadTorque::Kind::OverTime ||
              p.load.kind == ir::LoadTorque::Kind::OverAngle;
    for (const ir::Tensioner& t : m_.tensioners) {
      friction = friction || !t.hydraulic();
      valves = valves || t.hydraulic();
      stops = stops || t.stops;
    }
    std::string what = "static equilibrium: crank frozen at its t = 0 position";
    if (loads) what += ", loads at their mean";
    if (friction) what += ", no friction on the arms";
    if (valves) what += ", check valves open";
    if (stops) what += ", no stops";
    p_.staticMode = b_.slot("static_", Type::Flag, Storage::Parameter, "", what);
    bool halting = false;
    for (const ir::Tensioner& t : m_.tensioners)
      halting = halting || !t.contacts.empty() || !t.clearances.empty();
    if (halting)
      p_.halt = b_.slot("halt_", Type::Text, Storage::Mode, "",
                        "set by a contact or clearance guard: the run ends there");
  }

  // Where the drive file declares each element, for run-time messages: each
  // line counted from the previous entry's (sources.hpp).
  void sourceTable() {
    elements_ = sourceElements(m_);
    std::vector<NodeId> entries;
    int line = 0;
    for (const SourceElement& e : elements_) {
      entries.push_back(call(Kernel::MakeSourcePosition, {b_.text(e.label),
                                                          integer(e.location.line - line),
                                                          integer(e.location.column)}));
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
    for (const ir::Tensioner& t : m_.tensioners) coordinateSource(t.coordinate, t.location);
  }
  void coordinateSource(int coordinate, const Location& location) {
    p_.coordinateSources.resize(static_cast<std::size_t>(m_.coordinateCount), -1);
    p_.coordinateSources[static_cast<std::size_t>(coordinate)] = sourceIndex(elements_, location);
  }
  // A message after where its element is declared.
  NodeId located(const Location& element, NodeId message) {
    return call(Kernel::Located,
                {ref(p_.sources), integer(sourceIndex(elements_, element)), message});
  }

  bool nextToAMovingSpan(const ir::Pulley& p) const {
    const int i = static_cast<int>(index(p));
    for (const ir::Span& s : m_.spans)
      if ((s.from == i || s.to == i) && moves(s)) return true;
    for (const ir::Tensioner& t : m_.tensioners)
      for (const ir::Tensioner::Clearance& c : t.clearances)
        if (span(c.span).from == i) return true;
    return false;
  }
  bool moves(const ir::Span& s) const {
    return pulley(s.from).tensioner >= 0 || pulley(s.to).tensioner >= 0;
  }

  NodeId realList(const std::vector<double>& values) {
    std::vector<NodeId> items;
    for (const double v : values) items.push_back(num(v));
    return b_.list(Type::RealList, std::move(items));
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
    arms_.resize(m_.tensioners.size());
    for (const ir::Tensioner& t : m_.tensioners) armConstants(t);
    excitationConstants();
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

  void armConstants(const ir::Tensioner& t) {
    ArmSlots& a = arm(t);
    const std::string& n = t.name;
    a.hydraulic = t.hydraulic();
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
    a.inertia = b_.constant(
        "kInertia_" + n, r.inertia, "kg*m^2",
        "arm and pulley about the pivot: J_arm + m L^2 = " + rt::roundTrip(t.armInertia) + " + " +
            rt::roundTrip(t.pulleyMass) + " L^2");
    a.intoBelt = b_.constant("kIntoBelt_" + n, integer(t.intoBelt));
    if (a.hydraulic) {
      a.strutAttachment =
          b_.constant("kStrutAttachment_" + n, r.strutAttachment, "m", "along the arm");
      a.strutAnchor = b_.constant("kStrutAnchor_" + n, pointOf(r.strutAnchor), "m");
      a.strut =
          b_.constant("kStrut_" + n,
                      call(Kernel::MakeStrut,
                           {num(r.strut.preload), num(r.strut.rate), num(r.strut.nominalLength),
                            num(r.strut.oilStiffness), num(r.strut.oilDamping)}),
                      "", "preload [N], rate [N/m], nominal length [m], c [N/m], d [N*s/m]");
    } else {
      a.springTorque = b_.constant("kSpringTorque_" + n, r.springTorque, "N*m",
                                   "at the nominal angle, into the belt");
      a.springRate = b_.constant("kSpringRate_" + n, r.springRate, "N*m/rad");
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

  const ir::Excitation* excitation() const {
    const int e = pulley(m_.crank).excitation;
    return e >= 0 ? &m_.excitations[static_cast<std::size_t>(e)] : nullptr;
  }

  // A speed-dependent value at the operating point: a constant, or a table
  // over speed interpolated there.
  NodeId speedDependent(const std::string& name, const ir::SpeedDependent& v, const char* unit) {
    if (!v.isTable) return ref(b_.constant(name, v.constant, unit));
    const SlotId speeds = b_.constant(name + "Speeds", realList(v.table.keys), "rad/s");
    const SlotId values = b_.constant(name + "Values", realList(v.table.values), unit);
    return call(Kernel::InterpolateClamped, {ref(speeds), ref(values), ref(p_.crankSpeed)});
  }

  void excitationConstants() {
    const ir::Excitation* e = excitation();
    if (!e) return;
    if (e->kind == ir::Excitation::Kind::Orders) {
      for (const ir::Harmonic& h : e->harmonics) {
        const std::string base = "kOrder" + orderName(h.order);
        harmonicAmplitudes_.push_back(speedDependent(base + "Amplitude", h.amplitude, "rad"));
        harmonicPhases_.push_back(speedDependent(base + "Phase", h.phase, "rad"));
        harmonicOrders_.push_back(h.order);
      }
      return;
    }
    const ir::TimeSeries& s = e->series;
    const SlotId angles = b_.constant("kSeriesCrankAngle", realList(s.crankAngle), "rad",
                                      "excitation " + e->name + "): one engine cycle from " +
                                          s.file + " (content hash " + s.fileHash +
                                          "): crank angle deviation over the nominal crank angle");
    const SlotId deviation = b_.constant("kSeriesDeviation", realList(s.deviation), "rad");
    series_ = b_.constant(
        "series_", call(Kernel::MakeSpline, {ref(angles), ref(deviation), ref(cycleAngle_)}));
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

  void modes() {
    for (std::size_t k = 0; k < m_.spans.size(); ++k)
      spans_[k].mode = b_.slot("mode_" + spanId(span(static_cast<int>(k))), Type::SpanMode,
                               Storage::Mode, "", "taut or slack");
    for (const ir::Tensioner& t : m_.tensioners) {
      ArmSlots& a = arm(t);
      if (!a.hydraulic)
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
    if (!harmonicOrders_.empty()) {
      std::vector<NodeId> items;
      for (std::size_t i = 0; i < harmonicOrders_.size(); ++i)
        items.push_back(call(Kernel::Harmonic, {num(harmonicOrders_[i]), harmonicAmplitudes_[i],
                                                harmonicPhases_[i]}));
      harmonics_ = b_.slot("harmonics_", Type::HarmonicList, Storage::Parameter, "",
                           "the engine orders at this speed");
      b_.set(op, harmonics_, b_.list(Type::HarmonicList, std::move(items)));
    }
  }

  // ---------------------------------------------------------- kinematics

  NodeId crankMotion() {
    const ir::Excitation* e = excitation();
    if (!e) return call(Kernel::FrozenCrank, {num(0.0)});  // uniform rotation
    const auto at = [&](NodeId time) {
      return e->kind == ir::Excitation::Kind::Orders
                 ? call(Kernel::OrderExcitation, {ref(harmonics_), ref(p_.crankSpeed), time})
                 : call(Kernel::SeriesExcitation, {ref(series_), ref(p_.crankSpeed), time});
    };
    return b_.select(isStatic(),
                     call(Kernel::FrozenCrank, {call(Kernel::CrankAngle, {at(num(0.0))})}),
                     at(ref(p_.time)));
  }

  void kinematics() {
    crank_ = b_.kinematic("crank", crankMotion(), "rad, rad/s",
                          "the crank's deviation from uniform rotation");
    for (const ir::Pulley& p : m_.pulleys) {
      PulleySlots& s = slots(p);
      const NodeId angle = p.prescribed ? call(Kernel::CrankAngle, {ref(crank_)}) : ref(s.angle);
      const NodeId rate = p.prescribed ? call(Kernel::CrankRate, {ref(crank_)}) : ref(s.rate);
      s.u = b_.kinematic("u_" + p.name, call(Kernel::Multiply, {ref(s.radius), angle}), "m",
                         "belt displacement at " + p.name + ": u = r * rotation deviation");
      s.du = b_.kinematic("du_" + p.name, call(Kernel::Multiply, {ref(s.radius), rate}), "m/s");
    }
    for (const ir::Tensioner& t : m_.tensioners) {
      ArmSlots& a = arm(t);
      a.angle = b_.kinematic("angle_" + t.name, armAngleNow(a), "rad",
                             t.name + ": the arm places " + pulley(t.pulley).name);
      a.rate = b_.kinematic("rate_" + t.name, ref(a.rateState), "rad/s");
      a.direction =
          b_.kinematic("direction_" + t.name,
                       call(Kernel::Rotated, {ref(a.nominalDirection), ref(a.angleState)}));
      a.position = b_.kinematic(
          "position_" + t.name,
          call(Kernel::ArmPositionOf, {ref(a.pivot), ref(a.armLength), ref(a.direction)}));
    }
    for (std::size_t k = 0; k < m_.spans.size(); ++k) spanKinematics(k);
    for (const ir::Tensioner& t : m_.tensioners) armTorques(t);
  }

  // d(stretch)/d(centre) times the centre's velocity, for an end on an arm.
  NodeId plusCenterVelocity(NodeId sum, SlotId partials, const ir::Pulley& p, bool leaving) {
    if (p.tensioner < 0) return sum;
    const ArmSlots& a = arm(armOf(p));
    const NodeId byCenter =
        call(leaving ? Kernel::PartialsByLeavingCenter : Kernel::PartialsByArrivingCenter,
             {ref(partials)});
    const NodeId perAngle = call(Kernel::PositionPerAngle, {ref(a.position)});
    for (const Kernel axis : {Kernel::PointX, Kernel::PointY}) {
      const NodeId velocity = call(Kernel::Multiply, {call(axis, {perAngle}), ref(a.rate)});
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

  void armTorques(const ir::Tensioner& t) {
    ArmSlots& a = arm(t);
    const ir::Pulley& p = pulley(t.pulley);
    const std::size_t leaving = spanIndexOf(p, false), arriving = spanIndexOf(p, true);
    const std::string& n = t.name;
    a.belt = b_.kinematic(
        "belt_" + n,
        call(Kernel::ArmBeltTorque,
             {call(Kernel::PositionPerAngle, {ref(a.position)}), force(leaving),
              call(Kernel::PartialsByLeavingCenter, {ref(spans_[leaving].partials)}),
              force(arriving),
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

  // ---------------------------------------------------------------- rhs

  // The strut's rate of lengthening.
  NodeId strutRate(const ArmSlots& a) {
    return call(Kernel::Multiply,
                {call(Kernel::StrutLengthPerAngle, {ref(a.strutGeometry)}), ref(a.rate)});
  }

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
    for (const ir::Tensioner& t : m_.tensioners) {
      const ArmSlots& a = arm(t);
      b_.derivative(r, a.angleState, ref(a.rateState),
                    t.name + ": J d2(angle)/dt2 = belt + " +
                        (a.hydraulic ? "strut + stop" : "spring + stop + friction"),
                    t.location);
      const NodeId free =
          call(Kernel::CoordinateAcceleration, {ref(a.inertia), ref(a.other), num(0.0)});
      if (a.hydraulic) {
        b_.derivative(r, a.rateState, free);
        // eqs (11)-(12): the damper force through the check valve
        b_.derivative(
            r, a.damperState,
            b_.select(isStatic(), num(0.0),
                      call(Kernel::HydraulicForceRate,
                           {ref(a.strut), ref(a.valveMode), ref(a.hydraulicForce), strutRate(a)})),
            "eqs (11)-(12): the damper force through the check valve");
      } else {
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

  // -------------------------------------------------------------- guards

  Guard& guard(std::string name, NodeId value, NodeId label, Location source) {
    Guard g;
    g.name = std::move(name);
    g.value = value;
    g.label = label;
    g.source = source;
    p_.guards.push_back(std::move(g));
    return p_.guards.back();
  }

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
    for (const ir::Tensioner& t : m_.tensioners) armGuards(t);
  }

  void armGuards(const ir::Tensioner& t) {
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
    } else {
      for (int side = 0; side < 2; ++side) {
        Guard& g =
            guard("kGuard_" + n + "_Friction" + std::to_string(side),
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
          call(Kernel::ClearanceGuard, {center(s.from), ref(slots(pulley(s.from)).signedRadius),
                                        unit, length, center(c.pulley), ref(slots(other).radius)}),
          call(Kernel::ClearanceGuardName, {b_.text(s.name), b_.text(other.name)}), t.location);
      g.halts = true;
      const NodeId message =
          c.otherTensioner < 0
              ? call(Kernel::ClearanceMessage, {b_.text(n), b_.text(s.name), b_.text(other.name),
                                                armAngleNow(a), ref(p_.time)})
              : call(
                    Kernel::ClearanceMessageOfTwo,
                    {b_.text(n), b_.text(s.name), b_.text(other.name), armAngleNow(a), ref(p_.time),
                     b_.text(m_.tensioners[static_cast<std::size_t>(c.otherTensioner)].name)});
      b_.set(g.onSwitch, p_.halt, located(t.location, message));
    }
  }

  // An arm that came to rest sticks only if friction can hold it.
  void afterSwitch() {
    Block& after = p_.afterSwitch;
    bool mechanical = false;
    for (const ArmSlots& a : arms_) mechanical = mechanical || !a.hydraulic;
    if (!mechanical) return;
    b_.compute(after);
    for (const ArmSlots& a : arms_)
      if (!a.hydraulic)
        b_.set(after, a.armMode,
               call(Kernel::ArmModeAtRest, {ref(a.armMode), ref(a.rateState), ref(a.friction),
                                            ref(a.intoBelt), ref(a.other)}));
  }

  // The modes from the state: stops from the angles, then the spans from
  // their tensions, then the arms with the span modes just set.
  void reset() {
    Block& r = p_.reset;
    if (p_.halt >= 0) b_.set(r, p_.halt, b_.text(""));
    for (const ir::Tensioner& t : m_.tensioners) {
      const ArmSlots& a = arm(t);
      if (t.stops)
        b_.set(r, a.stopMode, call(Kernel::StopModeOf, {ref(a.stops), armAngleNow(a)}));
    }
    b_.compute(r);
    for (const SpanSlots& sp : spans_)
      b_.set(r, sp.mode, call(Kernel::SpanModeOf, {ref(sp.tension)}));
    if (arms_.empty()) return;
    b_.compute(r);
    for (const ArmSlots& a : arms_) {
      if (a.hydraulic)
        b_.set(r, a.valveMode, call(Kernel::ValveModeOf, {ref(a.hydraulicForce), strutRate(a)}));
      else
        b_.set(r, a.armMode,
               call(Kernel::ModeOfRate,
                    {ref(a.friction), ref(a.intoBelt), ref(a.rate), ref(a.other)}));
    }
  }

  // ------------------------------------------------------------- outputs

  void output(std::string name, std::string unit, double scale, rt::Statistic statistic,
              NodeId value, std::string whenZero = {}) {
    b_.output(p_.outputs, {std::move(name), std::move(unit), scale, statistic, std::move(whenZero)},
              value);
  }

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
      else
        output(t.name + ".locked", "1", 1.0, rt::Statistic::Fraction,
               call(Kernel::LockedFraction, {ref(a.armMode)}));
    }
  }

  // --------------------------------------------------- energy and power

  // Energy of the deviation motion: kinetic energy plus the energy stored in
  // spans, springs, stops and struts (physics.md §9).
  void energy() {
    Block& e = p_.energy;
    const SlotId sum = b_.sum(e, "e", "J");
    // 0.5 J w^2, evaluated as ((0.5 J) w) w
    const auto kinetic = [&](SlotId inertia, NodeId rate) {
      return call(Kernel::Multiply,
                  {call(Kernel::Multiply, {call(Kernel::Multiply, {num(0.5), ref(inertia)}), rate}),
                   rate});
    };
    for (const ir::Pulley& p : m_.pulleys)
      if (!p.prescribed) b_.accumulate(e, sum, kinetic(slots(p).inertia, ref(slots(p).rate)));
    for (const SpanSlots& sp : spans_)
      b_.accumulate(e, sum, call(Kernel::SpanStrainEnergy, {ref(sp.parameters), ref(sp.stretch)}));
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

  // Power taken and not stored: span damping, stops, friction and dampers.
  void dissipation() {
    Block& d = p_.dissipation;
    const SlotId sum = b_.sum(d, "p", "W");
    for (const SpanSlots& sp : spans_)
      b_.accumulate(d, sum,
                    call(Kernel::SpanDissipation,
                         {ref(sp.parameters), ref(sp.mode), ref(sp.stretch), ref(sp.stretchRate)}));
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
      else
        b_.accumulate(
            d, sum,
            call(Kernel::FrictionDissipation, {ref(a.friction), ref(a.armMode), ref(a.rate)}));
    }
  }

  // Why the state is not a position the drive can take (tensioner.hpp).
  void infeasibility() {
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

  const ir::Model& m_;
  Program p_;
  Builder b_;
  std::vector<PulleySlots> pulleys_;
  std::vector<SpanSlots> spans_;
  std::vector<ArmSlots> arms_;
  SlotId massPerLength_ = -1, cycleAngle_ = -1, beltSpeed_ = -1, harmonics_ = -1, series_ = -1;
  SlotId crank_ = -1;
  std::vector<SourceElement> elements_;
  std::vector<double> harmonicOrders_;
  std::vector<NodeId> harmonicAmplitudes_, harmonicPhases_;
};

}  // namespace

Program buildEquations(const ir::Model& model) {
  return DriveEquations(model).build();
}

}  // namespace beltc::eq

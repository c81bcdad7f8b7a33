// The equations of the generated model. Every sum and every kernel call here
// has its counterpart, in the same order, in interpreter/interpreted_model.cpp.
#include <algorithm>
#include <string>

#include "codegen/emitter.hpp"

namespace beltc::codegen {

namespace {
bool hydraulic(const ir::Tensioner& t) {
  return t.kind == ir::Tensioner::Kind::Hydraulic;
}
}  // namespace

void Emitter::armAliases(bool writable) {
  for (const ir::Tensioner& t : m_.tensioners)
    out_ << "    " << (writable ? "" : "const ") << "rt::ArmState& " << arm(t) << " = k.arms["
         << armIndex(t) << "];\n";
}

// ------------------------------------------------------- equations of motion

void Emitter::rhs() {
  out_ << "  // Equations of motion. The belt torque on each pulley is the virtual work of\n"
       << "  // its two spans; d(stretch)/du is -1 for the leaving span and +1 for the\n"
       << "  // arriving one (eq. 3).\n"
       << "  void rhs(double t, const State& y, State& dy) const {\n"
       << "    const Kinematics k = kinematics(t, y);\n";
  armAliases();
  for (const ir::Pulley& p : m_.pulleys) {
    if (p.prescribed) continue;
    const ir::Span& leaving = span(p, false);
    const ir::Span& arriving = span(p, true);
    out_ << "    // " << p.name << " (" << where(p.location)
         << "): J dw/dt = Q - M_load, Q = r (F_leave - F_arrive)\n"
         << "    dy[" << stateIndex(p, false) << "] = y[" << stateIndex(p, true) << "];\n"
         << "    dy[" << stateIndex(p, true) << "] = rt::coordinateAcceleration(\n"
         << "        kInertia_" << p.name << ",\n"
         << "        rt::beltTorque(kRadius_" << p.name << ",\n"
         << "                       force(k, " << spanIndex(leaving) << "), -1.0,\n"
         << "                       force(k, " << spanIndex(arriving) << "), 1.0),\n"
         << "        static_ ? kLoad_" << p.name << ".mean()\n"
         << "                : kLoad_" << p.name << ".at(t, nominalSpeed_[" << pulleyIndex(p)
         << "] * t + y[" << stateIndex(p, false) << "]));\n";
  }
  for (const ir::Tensioner& t : m_.tensioners) armEquation(t);
  out_ << "  }\n\n";
}

void Emitter::armEquation(const ir::Tensioner& t) {
  const std::string a = arm(t), n = t.name;
  out_ << "    // " << n << " (" << where(t.location) << "): J d2(angle)/dt2 = belt + "
       << (hydraulic(t) ? "strut" : "spring") << " + stop" << (hydraulic(t) ? "" : " + friction")
       << "\n"
       << "    dy[" << stateIndex(t.coordinate, false) << "] = y[" << stateIndex(t.coordinate, true)
       << "];\n";
  if (hydraulic(t)) {
    out_ << "    dy[" << stateIndex(t.coordinate, true)
         << "] = rt::coordinateAcceleration(kInertia_" << n << ", " << a << ".other, 0.0);\n"
         << "    // eqs (11)-(12): the damper force through the check valve\n"
         << "    dy[" << t.internalState << "] = static_ ? 0.0\n"
         << "                      : rt::hydraulicForceRate(kStrut_" << n << ", valveModes_["
         << armIndex(t) << "], " << a << ".hydraulicForce,\n"
         << "                                               " << a << ".strut.lengthPerAngle * "
         << a << ".rate);\n";
    return;
  }
  out_ << "    dy[" << stateIndex(t.coordinate, true) << "] =\n"
       << "        static_ ? rt::coordinateAcceleration(kInertia_" << n << ", " << a
       << ".other, 0.0)\n"
       << "                : rt::frictionArmAcceleration(\n"
       << "                      armModes_[" << armIndex(t) << "], kInertia_" << n << ", " << a
       << ".other,\n"
       << "                      rt::frictionTorque(kFriction_" << n << ", armModes_["
       << armIndex(t) << "], kIntoBelt_" << n << ", " << a << ".other));\n";
}

// ------------------------------------------------------------------ events

void Emitter::events() {
  out_ << "  // Events: each span goes slack when its tension falls through zero and\n"
       << "  // becomes taut again when it rises through zero (eq. 6)";
  if (!m_.tensioners.empty())
    out_ << "; arms stick and break loose,\n  // reach and leave their stops, check valves open "
            "and close";
  bool contacts = false, clearances = false;
  for (const ir::Tensioner& t : m_.tensioners) {
    contacts = contacts || !t.contacts.empty();
    clearances = clearances || !t.clearances.empty();
  }
  const std::string halting =
      std::string(contacts ? "a pulley on an arm touching another pulley" : "") +
      (contacts && clearances ? ",\n  // or " : "") +
      (clearances ? "the belt touching a pulley it is not routed over" : "");
  if (!halting.empty()) out_ << ";\n  // " << halting << " ends the simulation";
  out_ << ".\n  int guardCount() const { return " << guardCount() << "; }\n";
  guardsFunction();
  guardNameFunction();
  switchModesFunction();
  resetModesFunction();
  if (!halting.empty())
    out_ << "  // Set when " << halting << " ends the simulation (hybrid.hpp).\n"
         << "  std::string haltReason() const { return halt_; }\n\n";
}

void Emitter::guardsFunction() {
  out_ << "  void guards(double t, const State& y, double* g) const {\n"
       << "    const Kinematics k = kinematics(t, y);\n";
  armAliases();
  out_ << "    for (int s = 0; s < kSpanCount; ++s) g[s] = rt::spanGuard(modes_[s], "
          "k.tension[s]);\n";
  for (const ir::Tensioner& t : m_.tensioners) {
    const std::string a = arm(t), i = armIndex(t), n = t.name;
    int g = firstGuard(t);
    if (hydraulic(t)) {
      out_ << "    g[" << g++ << "] = rt::valveGuard(valveModes_[" << i << "], " << a
           << ".hydraulicForce, " << a << ".strut.lengthPerAngle * " << a << ".rate);\n";
    } else {
      for (int side = 0; side < 2; ++side)
        out_ << "    g[" << g++ << "] = rt::frictionGuard(kFriction_" << n << ", armModes_[" << i
             << "], " << side << ", kIntoBelt_" << n << ", " << a << ".rate, " << a << ".other);\n";
    }
    if (t.hasStops)
      for (int side = 0; side < 2; ++side)
        out_ << "    g[" << g++ << "] = rt::stopGuard(kStops_" << n << ", stopModes_[" << i << "], "
             << side << ", " << a << ".angle);\n";
    for (const int o : t.contacts)
      out_ << "    g[" << g++ << "] = rt::contactGuard(" << a << ".position.center, " << center(o)
           << ", kRadius_" << pulley(t.pulley).name << " + kRadius_" << pulley(o).name << ");\n";
    for (const ir::Tensioner::Clearance& c : t.clearances)
      out_ << "    g[" << g++ << "] = rt::clearanceGuard(" << clearanceArguments(c) << ");\n";
  }
  out_ << "  }\n";
}

void Emitter::guardNameFunction() {
  out_ << "  std::string guardName(int g) const {\n"
       << "    if (g < kSpanCount) return rt::spanGuardName(kSpanNames[g], modes_[g]);\n";
  if (!m_.tensioners.empty()) {
    out_ << "    switch (g) {\n";
    for (const ir::Tensioner& t : m_.tensioners) {
      const std::string i = armIndex(t), n = quoted(t.name);
      int g = firstGuard(t);
      if (hydraulic(t)) {
        out_ << "      case " << g++ << ": return rt::valveGuardName(" << n << ", valveModes_[" << i
             << "]);\n";
      } else {
        for (int side = 0; side < 2; ++side)
          out_ << "      case " << g++ << ": return rt::frictionGuardName(" << n << ", armModes_["
               << i << "], " << side << ");\n";
      }
      if (t.hasStops)
        for (int side = 0; side < 2; ++side)
          out_ << "      case " << g++ << ": return rt::stopGuardName(" << n << ", stopModes_[" << i
               << "], " << side << ");\n";
      for (const int o : t.contacts)
        out_ << "      case " << g++ << ": return rt::contactGuardName("
             << quoted(pulley(t.pulley).name) << ", " << quoted(pulley(o).name) << ");\n";
      for (const ir::Tensioner::Clearance& c : t.clearances)
        out_ << "      case " << g++ << ": return rt::clearanceGuardName("
             << quoted(m_.spans[static_cast<std::size_t>(c.span)].name) << ", "
             << quoted(pulley(c.pulley).name) << ");\n";
    }
    out_ << "    }\n";
  }
  out_ << "    return \"guard \" + std::to_string(g);\n  }\n";
}

void Emitter::switchModesFunction() {
  const bool anyMechanical = std::any_of(m_.tensioners.begin(), m_.tensioners.end(),
                                         [](const ir::Tensioner& t) { return !hydraulic(t); });
  out_ << "  void switchModes(const std::vector<int>& fired, double "
       << (anyMechanical || anyHaltingGuard() ? "t" : "")
       << ", State& " << (m_.tensioners.empty() ? "" : "y") << ") {\n";
  if (anyHaltingGuard()) out_ << "    halt_.clear();  // says whether this switch ends the simulation\n";
  out_ << "    for (const int g : fired) {\n"
       << "      if (g < kSpanCount) {\n"
       << "        modes_[g] = rt::otherSpanMode(modes_[g]);\n"
       << "        continue;\n"
       << "      }\n";
  if (!m_.tensioners.empty()) {
    out_ << "      switch (g) {\n";
    for (const ir::Tensioner& t : m_.tensioners) {
      const std::string i = armIndex(t);
      int g = firstGuard(t);
      if (hydraulic(t)) {
        out_ << "        case " << g++ << ":  // " << t.name << "'s check valve\n"
             << "          valveModes_[" << i << "] = rt::switchValve(valveModes_[" << i << "]);\n"
             << "          if (valveModes_[" << i << "] == rt::ValveMode::Open) y["
             << t.internalState << "] = 0.0;\n"
             << "          break;\n";
      } else {
        out_ << "        case " << g << ":\n        case " << g + 1 << ":  // " << t.name
             << "'s friction\n"
             << "          if (armModes_[" << i << "] == rt::ArmMode::Stuck) {\n"
             << "            armModes_[" << i << "] = g == " << g
             << " ? rt::ArmMode::SlidingIn : rt::ArmMode::SlidingOut;\n"
             << "          } else {  // came to rest: sticks or slides back, below\n"
             << "            y[" << stateIndex(t.coordinate, true) << "] = 0.0;\n"
             << "            armModes_[" << i << "] = rt::ArmMode::Stuck;\n"
             << "          }\n"
             << "          break;\n";
        g += 2;
      }
      if (t.hasStops) {
        out_ << "        case " << g << ":\n        case " << g + 1 << ":  // " << t.name
             << "'s stops\n"
             << "          stopModes_[" << i << "] = rt::switchStop(stopModes_[" << i << "], g - "
             << g << ");\n"
             << "          break;\n";
        g += 2;
      }
      for (const int o : t.contacts)
        out_ << "        case " << g++ << ":  // " << pulley(t.pulley).name << " touches "
             << pulley(o).name << ": the simulation ends\n"
             << "          halt_ = rt::contactMessage(" << quoted(t.name) << ", "
             << quoted(pulley(t.pulley).name) << ", " << quoted(pulley(o).name)
             << ", kNominalAngle_" << t.name << " + y[" << stateIndex(t.coordinate, false)
             << "], t);\n"
             << "          break;\n";
      for (const ir::Tensioner::Clearance& c : t.clearances) {
        const std::string& span = m_.spans[static_cast<std::size_t>(c.span)].name;
        out_ << "        case " << g++ << ":  // " << span << " touches " << pulley(c.pulley).name
             << ": the simulation ends\n"
             << "          halt_ = rt::clearanceMessage(" << quoted(t.name) << ", " << quoted(span)
             << ", " << quoted(pulley(c.pulley).name) << ", kNominalAngle_" << t.name << " + y["
             << stateIndex(t.coordinate, false) << "], t"
             << (c.otherTensioner < 0
                     ? std::string()
                     : ", " + quoted(m_.tensioners[static_cast<std::size_t>(c.otherTensioner)].name))
             << ");\n"
             << "          break;\n";
      }
    }
    out_ << "      }\n";
  }
  out_ << "    }\n";
  if (anyMechanical) {
    out_ << "    // An arm that came to rest sticks only if friction can hold it.\n"
         << "    const Kinematics k = kinematics(t, y);\n";
    for (const ir::Tensioner& t : m_.tensioners) {
      if (hydraulic(t)) continue;
      out_ << "    const rt::ArmState& " << arm(t) << " = k.arms[" << armIndex(t) << "];\n";
      const std::string i = armIndex(t);
      out_ << "    if (armModes_[" << i << "] == rt::ArmMode::Stuck && y["
           << stateIndex(t.coordinate, true) << "] == 0.0)\n"
           << "      armModes_[" << i << "] = rt::modeAtRest(kFriction_" << t.name << ", kIntoBelt_"
           << t.name << ", " << arm(t) << ".other);\n";
    }
  }
  out_ << "  }\n";
}

void Emitter::resetModesFunction() {
  out_ << "  void resetModes(double t, const State& y) {\n";
  if (anyHaltingGuard()) out_ << "    halt_.clear();\n";
  for (const ir::Tensioner& t : m_.tensioners)
    if (t.hasStops)
      out_ << "    stopModes_[" << armIndex(t) << "] = rt::stopModeOf(kStops_" << t.name
           << ", kNominalAngle_" << t.name << " + y[" << stateIndex(t.coordinate, false) << "]);\n";
  out_ << "    {\n"
       << "      const Kinematics k = kinematics(t, y);\n"
       << "      for (int s = 0; s < kSpanCount; ++s) modes_[s] = rt::spanModeOf(k.tension[s]);\n"
       << "    }\n";
  if (!m_.tensioners.empty()) {
    out_ << "    // The arm torques with the span modes just set.\n"
         << "    const Kinematics k = kinematics(t, y);\n";
    armAliases();
    for (const ir::Tensioner& t : m_.tensioners) {
      const std::string a = arm(t), i = armIndex(t);
      if (hydraulic(t))
        out_ << "    valveModes_[" << i << "] = rt::valveModeOf(" << a << ".hydraulicForce, " << a
             << ".strut.lengthPerAngle * " << a << ".rate);\n";
      else
        out_ << "    armModes_[" << i << "] = rt::modeOfRate(kFriction_" << t.name << ", kIntoBelt_"
             << t.name << ", " << a << ".rate, " << a << ".other);\n";
    }
  }
  out_ << "  }\n\n";
}

// ----------------------------------------------------------------- outputs

void Emitter::outputs() {
  out_ << "  // Outputs, in the order of outputColumns() (SI units).\n"
       << "  void outputs(double t, const State& y, double* out) const {\n"
       << "    const Kinematics k = kinematics(t, y);\n";
  armAliases();
  out_ << "    out[0] = crankSpeed_ * t + k.crank.angle;\n";
  int column = 1;
  for (const ir::Pulley& p : m_.pulleys) {
    out_ << "    out[" << column++ << "] = nominalSpeed_[" << pulleyIndex(p) << "] + "
         << (p.prescribed ? std::string("k.crank.rate") : "y[" + stateIndex(p, true) + "]")
         << ";\n";
  }
  for (const ir::Span& s : m_.spans)
    out_ << "    out[" << column++ << "] = force(k, " << spanIndex(s) << ");\n";
  out_ << "    const double centrifugal = kMassPerLength * beltSpeed_ * beltSpeed_;\n";
  const auto direction = [&](const ir::Span& s) {
    const std::string id = spanId(s);
    if (!moves(s)) return "kDirectionX_" + id + ", kDirectionY_" + id;
    const std::string e = "k.partials[" + spanIndex(s) + "].unit";
    return e + ".x, " + e + ".y";
  };
  for (const ir::Pulley& p : m_.pulleys) {
    const ir::Span& in = span(p, true);
    const ir::Span& outgoing = span(p, false);
    out_ << "    out[" << column++ << "] = rt::hubLoad(\n"
         << "        force(k, " << spanIndex(in) << "), " << direction(in) << ",\n"
         << "        force(k, " << spanIndex(outgoing) << "), " << direction(outgoing) << ",\n"
         << "        centrifugal);\n";
  }
  for (const ir::Tensioner& t : m_.tensioners) {
    const std::string a = arm(t), n = t.name;
    out_ << "    out[" << column << "] = " << a << ".angle;\n"
         << "    out[" << column + 1 << "] = rt::armDisplacement(kArmLength_" << n << ", kIntoBelt_"
         << n << ", " << a << ".angle, kNominalAngle_" << n << ");\n"
         << "    out[" << column + 2 << "] = " << a << ".belt;\n";
    column += 3;
    if (hydraulic(t))
      out_ << "    out[" << column++ << "] = " << a << ".strutForce + " << a
           << ".hydraulicForce;\n";
    else
      out_ << "    out[" << column++ << "] = armModes_[" << armIndex(t)
           << "] == rt::ArmMode::Stuck ? 1.0 : 0.0;\n";
  }
  out_ << "  }\n\n";
}

void Emitter::energy() {
  out_ << "  // Energy of the deviation motion: kinetic energy plus the energy stored in\n"
       << "  // spans, springs, stops and struts.\n"
       << "  double energy(double t, const State& y) const {\n"
       << "    const Kinematics k = kinematics(t, y);\n";
  armAliases();
  out_ << "    double e = 0;\n";
  for (const ir::Pulley& p : m_.pulleys) {
    if (p.prescribed) continue;
    out_ << "    e += 0.5 * kInertia_" << p.name << " * y[" << stateIndex(p, true) << "] * y["
         << stateIndex(p, true) << "];\n";
  }
  for (const ir::Span& s : m_.spans)
    out_ << "    e += rt::spanStrainEnergy(" << spanParameters(s) << ", k.stretch[" << spanIndex(s)
         << "]);\n";
  for (const ir::Tensioner& t : m_.tensioners) {
    const std::string a = arm(t), i = armIndex(t), n = t.name;
    out_ << "    e += 0.5 * kInertia_" << n << " * " << a << ".rate * " << a << ".rate;\n";
    if (t.hasStops)
      out_ << "    e += rt::stopEnergy(kStops_" << n << ", stopModes_[" << i << "], " << a
           << ".angle);\n";
    if (hydraulic(t))
      out_ << "    e += rt::strutSpringEnergy(kStrut_" << n << ", " << a << ".strut.length) +\n"
           << "         rt::hydraulicEnergy(kStrut_" << n << ", valveModes_[" << i << "], " << a
           << ".hydraulicForce);\n";
    else
      out_ << "    e += rt::springEnergy(kSpringTorque_" << n << ", kSpringRate_" << n
           << ", kIntoBelt_" << n << ", " << a << ".angle, kNominalAngle_" << n << ");\n";
  }
  out_ << "    return e;\n  }\n\n";
  out_ << "  // Power taken and not stored: span damping (span.hpp, spanDissipation),\n"
       << "  // stops, friction and dampers.\n"
       << "  double dissipatedPower(double t, const State& y) const {\n"
       << "    const Kinematics k = kinematics(t, y);\n";
  armAliases();
  out_ << "    double p = 0;\n";
  for (const ir::Span& s : m_.spans)
    out_ << "    p += rt::spanDissipation(" << spanParameters(s) << ", modes_[" << spanIndex(s)
         << "], k.stretch[" << spanIndex(s) << "], k.stretchRate[" << spanIndex(s) << "]);\n";
  for (const ir::Tensioner& t : m_.tensioners) {
    const std::string a = arm(t), i = armIndex(t), n = t.name;
    if (t.hasStops)
      out_ << "    p += rt::stopDissipation(kStops_" << n << ", stopModes_[" << i << "], " << a
           << ".angle, " << a << ".rate);\n";
    if (hydraulic(t))
      out_ << "    p += rt::hydraulicDissipation(kStrut_" << n << ", valveModes_[" << i << "], "
           << a << ".hydraulicForce);\n";
    else
      out_ << "    p += rt::frictionDissipation(kFriction_" << n << ", armModes_[" << i << "], "
           << a << ".rate);\n";
  }
  out_ << "    return p;\n  }\n\n";
}

void Emitter::infeasibility() {
  out_ << "  // Why the state is not a position the drive can take (tensioner.hpp).\n"
       << "  std::string infeasibility(double " << (m_.tensioners.empty() ? "" : "t")
       << ", const State& " << (m_.tensioners.empty() ? "" : "y") << ") const {\n";
  if (!m_.tensioners.empty()) {
    out_ << "    const Kinematics k = kinematics(t, y);\n";
    armAliases();
    for (const ir::Tensioner& t : m_.tensioners) {
      const ir::Pulley& own = pulley(t.pulley);
      out_ << "    {\n      const std::array<rt::PulleyDisc, " << m_.pulleys.size() - 1
           << "> others = {{\n";
      for (const ir::Pulley& p : m_.pulleys)
        if (&p != &own)
          out_ << "          {" << quoted(p.name) << ", " << center(p) << ", kRadius_" << p.name
               << "},\n";
      out_ << "      }};\n"
           << "      const std::string why = rt::armInfeasibility(\n"
           << "          " << quoted(t.name) << ", "
           << (t.hasStops ? "&kStops_" + t.name : "nullptr") << ", " << arm(t) << ".angle,\n"
           << "          {" << quoted(own.name) << ", " << center(own) << ", kRadius_" << own.name
           << "}, others);\n"
           << "      if (!why.empty()) return why;\n"
           << "    }\n";
    }
  }
  out_ << "    return {};\n  }\n\n";
}

// -------------------------------------------------------------- kinematics

void Emitter::kinematics(std::size_t harmonics, bool series) {
  out_ << " private:\n"
       << "  static constexpr std::array<const char*, kSpanCount> kSpanNames = {\n";
  for (const ir::Span& sp : m_.spans) out_ << "      " << quoted(sp.name) << ",\n";
  out_ << "  };\n\n";
  out_ << "  struct Kinematics {\n"
       << "    rt::CrankMotion crank;\n"
       << "    std::array<double, kPulleyCount> u, du;  // belt displacement at each pulley, m, "
          "m/s\n"
       << "    std::array<double, kSpanCount> stretch, stretchRate;  // eq. (3) and its rate\n"
       << "    std::array<double, kSpanCount> tension;  // eq. (6) without the max\n";
  if (anySpanMoves())
    out_
        << "    std::array<rt::SpanStretchPartials, kSpanCount> partials;  // where an end moves\n";
  if (!m_.tensioners.empty()) out_ << "    std::array<rt::ArmState, kArmCount> arms;\n";
  out_ << "  };\n\n";
  out_ << "  rt::CrankMotion crankMotion(double t) const {\n";
  if (harmonics || series) {
    out_ << "    if (static_) return {"
         << (series ? "rt::seriesExcitation(series_, crankSpeed_, 0.0).angle"
                    : "rt::orderExcitation(harmonics_, crankSpeed_, 0.0).angle")
         << ", 0.0};\n"
         << "    return "
         << (series ? "rt::seriesExcitation(series_, crankSpeed_, t)"
                    : "rt::orderExcitation(harmonics_, crankSpeed_, t)")
         << ";\n";
  } else {
    out_ << "    (void)t;\n    return {};  // uniform rotation\n";
  }
  out_ << "  }\n\n";
  out_ << "  Kinematics kinematics(double t, const State& y) const {\n"
       << "    Kinematics k;\n"
       << "    k.crank = crankMotion(t);\n"
       << "    // u = r * rotation deviation\n";
  armAliases(true);
  for (const ir::Pulley& p : m_.pulleys) {
    const std::string angle = p.prescribed ? "k.crank.angle" : "y[" + stateIndex(p, false) + "]";
    const std::string rate = p.prescribed ? "k.crank.rate" : "y[" + stateIndex(p, true) + "]";
    out_ << "    k.u[" << pulleyIndex(p) << "] = kRadius_" << p.name << " * " << angle << ";\n"
         << "    k.du[" << pulleyIndex(p) << "] = kRadius_" << p.name << " * " << rate << ";\n";
  }
  for (const ir::Tensioner& t : m_.tensioners) {
    const std::string a = arm(t), n = t.name;
    out_ << "    // " << n << ": the arm places " << pulley(t.pulley).name << "\n"
         << "    " << a << ".angle = kNominalAngle_" << n << " + y["
         << stateIndex(t.coordinate, false) << "];\n"
         << "    " << a << ".rate = y[" << stateIndex(t.coordinate, true) << "];\n"
         << "    " << a << ".direction = rt::rotated(kNominalDirection_" << n << ", y["
         << stateIndex(t.coordinate, false) << "]);\n"
         << "    " << a << ".position = rt::armPosition(kPivot_" << n << ", kArmLength_" << n
         << ", " << a << ".direction);\n";
  }
  out_ << "    // Spans, eqs (3) and (6). Between fixed centres eq. (3) reduces to\n"
       << "    // stretch = u_arrive - u_leave; where an end moves with an arm, the geometry\n"
       << "    // and its derivatives are evaluated (geometry.hpp).\n";
  for (const ir::Span& s : m_.spans) spanKinematics(s);
  for (const ir::Tensioner& t : m_.tensioners) armTorques(t);
  out_ << "    return k;\n  }\n\n"
       << "  double force(const Kinematics& k, Span s) const { return rt::spanForce(modes_[s], "
          "k.tension[s]); }\n\n";
}

// d(stretch)/d(centre) times the centre's velocity, for an end on an arm.
std::string Emitter::centerVelocityTerm(const ir::Span& s, bool leaving) const {
  const ir::Pulley& p = pulley(leaving ? s.from : s.to);
  if (p.tensioner < 0) return "";
  const std::string a = arm(armOf(p));
  const std::string partial =
      "k.partials[" + spanIndex(s) + "]." + (leaving ? "byLeavingCenter" : "byArrivingCenter");
  return " +\n        " + partial + ".x * (" + a + ".position.perAngle.x * " + a +
         ".rate) +\n        " + partial + ".y * (" + a + ".position.perAngle.y * " + a + ".rate)";
}

void Emitter::spanKinematics(const ir::Span& s) {
  const ir::Pulley& from = pulley(s.from);
  const ir::Pulley& to = pulley(s.to);
  const std::string id = spanIndex(s), f = pulleyIndex(from), b = pulleyIndex(to);
  if (!moves(s)) {
    out_ << "    k.stretch[" << id << "] = k.u[" << b << "] - k.u[" << f << "];\n"
         << "    k.stretchRate[" << id << "] = k.du[" << b << "] - k.du[" << f << "];\n";
  } else {
    const std::string partials = "k.partials[" + id + "]";
    out_ << "    " << partials << " = rt::spanStretchPartials(\n"
         << "        " << center(from) << ", " << center(to) << ", kSignedRadius_" << from.name
         << ", kSignedRadius_" << to.name << ",\n"
         << "        kReference_" << spanId(s) << ", k.u[" << f << "], k.u[" << b << "]);\n"
         << "    k.stretch[" << id << "] = " << partials << ".stretch;\n"
         << "    k.stretchRate[" << id << "] = " << partials << ".byLeaving * k.du[" << f << "] + "
         << partials << ".byArriving * k.du[" << b << "]" << centerVelocityTerm(s, true)
         << centerVelocityTerm(s, false) << ";\n";
  }
  out_ << "    k.tension[" << id << "] =\n        rt::spanTension(" << spanParameters(s)
       << ", k.stretch[" << id << "], k.stretchRate[" << id << "]);\n";
}

void Emitter::armTorques(const ir::Tensioner& t) {
  const std::string a = arm(t), n = t.name;
  const ir::Pulley& p = pulley(t.pulley);
  const std::string leaving = spanIndex(span(p, false)), arriving = spanIndex(span(p, true));
  out_ << "    // " << n << ": torques on the arm (" << where(t.location) << ")\n"
       << "    " << a << ".belt = rt::armBeltTorque(" << a << ".position.perAngle,\n"
       << "                                  force(k, " << leaving << "), k.partials[" << leaving
       << "].byLeavingCenter,\n"
       << "                                  force(k, " << arriving << "), k.partials[" << arriving
       << "].byArrivingCenter);\n";
  if (t.hasStops)  // the static equilibrium is sought without the stops (analysis.hpp)
    out_ << "    " << a << ".stop = static_ ? 0.0 : rt::stopTorque(kStops_" << n << ", stopModes_["
         << armIndex(t) << "], " << a << ".angle, " << a << ".rate);\n";
  else
    out_ << "    " << a << ".stop = 0.0;\n";
  if (hydraulic(t)) {
    out_ << "    " << a << ".strut = rt::strutGeometry(kPivot_" << n << ", kStrutAttachment_" << n
         << ", " << a << ".direction, kStrutAnchor_" << n << ");\n"
         << "    " << a << ".strutForce = rt::strutSpringForce(kStrut_" << n << ", " << a
         << ".strut.length);\n"
         << "    " << a << ".hydraulicForce = y[" << t.internalState << "];\n"
         << "    " << a << ".spring = rt::strutTorque(" << a << ".strutForce, " << a
         << ".hydraulicForce, " << a << ".strut.lengthPerAngle);\n";
  } else {
    out_ << "    " << a << ".spring = rt::springTorque(kSpringTorque_" << n << ", kSpringRate_" << n
         << ", kIntoBelt_" << n << ", " << a << ".angle,\n"
         << "                                   kNominalAngle_" << n << ");\n";
  }
  out_ << "    " << a << ".other = rt::armOtherTorque(" << a << ".belt, " << a << ".spring, " << a
       << ".stop);\n";
}

}  // namespace beltc::codegen

#include "interpreter/interpreted_model.hpp"

#include <algorithm>
#include <cmath>

#include "beltc/runtime/tables.hpp"
#include "compiler/results.hpp"

namespace beltc::interp {

namespace {
rt::LoadKind loadKind(ir::LoadTorque::Kind k) {
  switch (k) {
    case ir::LoadTorque::Kind::None:
      return rt::LoadKind::None;
    case ir::LoadTorque::Kind::Constant:
      return rt::LoadKind::Constant;
    case ir::LoadTorque::Kind::OverTime:
      return rt::LoadKind::OverTime;
    case ir::LoadTorque::Kind::OverAngle:
      return rt::LoadKind::OverAngle;
  }
  return rt::LoadKind::None;
}

rt::Point point(const ir::Vec2& v) {
  return {v.x, v.y};
}
}  // namespace

InterpretedModel::InterpretedModel(const ir::Model& model)
    : ir_(model),
      name_(model.name),
      coordinates_(model.coordinateCount),
      internalStates_(model.internalStateCount),
      cycleAngle_(model.cycleAngle),
      crank_(model.crank),
      massPerLength_(model.belt.massPerLength),
      columns_(beltc::outputColumns(model)),
      coordinateNames_(beltc::coordinateNames(model)) {
  pulleys_.reserve(ir_.pulleys.size());
  for (const ir::Pulley& p : ir_.pulleys) {
    Pulley q;
    q.name = p.name;
    q.center = point(p.center);
    q.radius = p.radius;
    q.signedRadius = p.rotationSense * p.radius;
    q.prescribed = p.prescribed;
    q.coordinate = p.coordinate;
    q.tensioner = p.tensioner;
    q.inertia = p.inertia;
    q.loadKeys = p.load.table.keys;
    q.loadValues = p.load.table.values;
    pulleys_.push_back(std::move(q));
  }
  // The load tables point into the pulleys' own vectors, which no longer move.
  for (std::size_t i = 0; i < pulleys_.size(); ++i) {
    const ir::LoadTorque& l = ir_.pulleys[i].load;
    pulleys_[i].load = {loadKind(l.kind), l.constant, pulleys_[i].loadKeys, pulleys_[i].loadValues};
  }
  for (std::size_t k = 0; k < ir_.spans.size(); ++k) {
    const ir::Span& s = ir_.spans[k];
    spans_.push_back(
        {s.name, s.from, s.to,
         rt::spanParameters(ir_.belt.tension, ir_.belt.stiffness, ir_.belt.damping, s.length),
         runtimeSpanReference(s),
         ir_.pulleys[static_cast<std::size_t>(s.from)].tensioner >= 0 ||
             ir_.pulleys[static_cast<std::size_t>(s.to)].tensioner >= 0});
    pulleys_[static_cast<std::size_t>(s.from)].leaving = static_cast<int>(k);
    pulleys_[static_cast<std::size_t>(s.to)].arriving = static_cast<int>(k);
  }
  modes_.assign(spans_.size(), rt::SpanMode::Taut);
  guardCount_ = static_cast<int>(spans_.size());
  for (const ir::Tensioner& t : ir_.tensioners) {
    Tensioner a;
    static_cast<rt::TensionerParameters&>(a) = runtimeTensioner(t);
    a.coordinate = t.coordinate;
    a.internalState = t.internalState;
    a.pulley = t.pulley;
    a.firstGuard = guardCount_;
    a.contacts = t.contacts;
    a.clearances = t.clearances;
    guardCount_ += a.guardCount();
    tensioners_.push_back(std::move(a));
  }
  const int e = ir_.pulleys[static_cast<std::size_t>(crank_)].excitation;
  if (e >= 0) {
    excitation_ = &ir_.excitations[static_cast<std::size_t>(e)];
    if (excitation_->kind == ir::Excitation::Kind::TimeSeries)
      series_ = rt::PeriodicSpline(excitation_->series.crankAngle, excitation_->series.deviation,
                                   cycleAngle_);
  }
  Evaluation& s = scratch_;
  for (auto* v : {&s.u, &s.du}) v->resize(pulleys_.size());
  s.center.resize(pulleys_.size());
  s.centerVelocity.resize(pulleys_.size());
  for (auto* v : {&s.tension, &s.stretch, &s.stretchRate}) v->resize(spans_.size());
  s.unit.resize(spans_.size());
  s.partials.resize(spans_.size());
  s.arms.resize(tensioners_.size());
}

void InterpretedModel::setOperatingPoint(double crankSpeed) {
  crankSpeed_ = crankSpeed;
  beltSpeed_ = pulleys_[static_cast<std::size_t>(crank_)].radius * crankSpeed;
  for (Pulley& p : pulleys_) p.nominalSpeed = beltSpeed_ / p.radius;
  harmonics_.clear();
  if (excitation_) harmonics_ = runtimeHarmonics(*excitation_, crankSpeed);
}

rt::CrankMotion InterpretedModel::crankMotion(double t) const {
  rt::CrankMotion m;
  if (!excitation_) return m;
  const double at = static_ ? 0.0 : t;
  m = excitation_->kind == ir::Excitation::Kind::Orders
          ? rt::orderExcitation(harmonics_, crankSpeed_, at)
          : rt::seriesExcitation(series_, crankSpeed_, at);
  if (static_) m.rate = 0;
  return m;
}

double InterpretedModel::force(const Evaluation& e, int span) const {
  const std::size_t k = static_cast<std::size_t>(span);
  return rt::spanForce(modes_[k], e.tension[k]);
}

// The unit vector of belt travel of a span: where both centres are fixed, the
// nominal one, as the generated code has it.
rt::Point InterpretedModel::unit(const Evaluation& e, std::size_t span) const {
  return spans_[span].moves ? e.unit[span] : spans_[span].reference.unit;
}

// Belt displacements and pulley centres, then each span's geometry from the
// current centres (eqs 1-2), its stretch (eq. 3) and tension (eq. 6), then
// the torques on each arm.
void InterpretedModel::evaluate(double t, const State& y, Evaluation& e) const {
  e.crank = crankMotion(t);
  for (std::size_t i = 0; i < pulleys_.size(); ++i) {
    const Pulley& p = pulleys_[i];
    const double angle = p.prescribed ? e.crank.angle : y[p.coordinate];
    const double rate = p.prescribed ? e.crank.rate : y[coordinates_ + p.coordinate];
    e.u[i] = p.radius * angle;
    e.du[i] = p.radius * rate;
    e.center[i] = p.center;
    e.centerVelocity[i] = {0.0, 0.0};
  }
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& t = tensioners_[j];
    rt::ArmState& a = e.arms[j];
    a.angle = t.nominalAngle + y[t.coordinate];
    a.rate = y[coordinates_ + t.coordinate];
    a.direction = rt::rotated(t.nominalDirection, y[t.coordinate]);
    a.position = rt::armPosition(t.pivot, t.armLength, a.direction);
    const std::size_t p = static_cast<std::size_t>(t.pulley);
    e.center[p] = a.position.center;
    e.centerVelocity[p] = {a.position.perAngle.x * a.rate, a.position.perAngle.y * a.rate};
  }
  for (std::size_t k = 0; k < spans_.size(); ++k) {
    const Span& s = spans_[k];
    const std::size_t from = static_cast<std::size_t>(s.from), to = static_cast<std::size_t>(s.to);
    const rt::SpanStretchPartials p =
        rt::spanStretchPartials(e.center[from], e.center[to], pulleys_[from].signedRadius,
                                pulleys_[to].signedRadius, s.reference, e.u[from], e.u[to]);
    // d(stretch)/dt = sum over the inputs of partial * rate (eqs 4-5)
    const double stretchRate = p.byLeaving * e.du[from] + p.byArriving * e.du[to] +
                               p.byLeavingCenter.x * e.centerVelocity[from].x +
                               p.byLeavingCenter.y * e.centerVelocity[from].y +
                               p.byArrivingCenter.x * e.centerVelocity[to].x +
                               p.byArrivingCenter.y * e.centerVelocity[to].y;
    e.partials[k] = p;
    e.stretch[k] = p.stretch;
    e.stretchRate[k] = stretchRate;
    e.unit[k] = p.unit;
    e.tension[k] = rt::spanTension(s.parameters, p.stretch, stretchRate);
  }
  for (std::size_t j = 0; j < tensioners_.size(); ++j) evaluateArm(tensioners_[j], y, e, e.arms[j]);
}

void InterpretedModel::evaluateArm(const Tensioner& t, const State& y, Evaluation& e,
                                   rt::ArmState& a) const {
  const Pulley& p = pulleys_[static_cast<std::size_t>(t.pulley)];
  a.belt = rt::armBeltTorque(a.position.perAngle, force(e, p.leaving),
                             e.partials[static_cast<std::size_t>(p.leaving)].byLeavingCenter,
                             force(e, p.arriving),
                             e.partials[static_cast<std::size_t>(p.arriving)].byArrivingCenter);
  // The static equilibrium is sought without the stops (analysis.hpp).
  a.stop = t.hasStops && !static_ ? rt::stopTorque(t.stops, t.stop, a.angle, a.rate) : 0.0;
  if (t.hydraulic) {
    a.strut = rt::strutGeometry(t.pivot, t.strutAttachment, a.direction, t.strutAnchor);
    a.strutForce = rt::strutSpringForce(t.strut, a.strut.length);
    a.hydraulicForce = y[t.internalState];
    a.spring = rt::strutTorque(a.strutForce, a.hydraulicForce, a.strut.lengthPerAngle);
  } else {
    a.spring = rt::springTorque(t.springTorque, t.springRate, t.intoBelt, a.angle, t.nominalAngle);
  }
  a.other = rt::armOtherTorque(a.belt, a.spring, a.stop);
}

void InterpretedModel::rhs(double t, const State& y, State& dy) const {
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  for (const Pulley& p : pulleys_) {
    if (p.prescribed) continue;
    const std::size_t leaving = static_cast<std::size_t>(p.leaving);
    const std::size_t arriving = static_cast<std::size_t>(p.arriving);
    // Virtual work of the two spans, with the partials of their stretch.
    const double torque =
        rt::beltTorque(p.radius, force(e, p.leaving), e.partials[leaving].byLeaving,
                       force(e, p.arriving), e.partials[arriving].byArriving);
    const double angle = p.nominalSpeed * t + y[p.coordinate];
    const double load = static_ ? p.load.mean() : p.load.at(t, angle);
    dy[p.coordinate] = y[coordinates_ + p.coordinate];
    dy[coordinates_ + p.coordinate] = rt::coordinateAcceleration(p.inertia, torque, load);
  }
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& t = tensioners_[j];
    const rt::ArmState& a = e.arms[j];
    dy[t.coordinate] = y[coordinates_ + t.coordinate];
    if (t.hydraulic) {
      dy[coordinates_ + t.coordinate] = rt::coordinateAcceleration(t.inertia, a.other, 0.0);
      dy[t.internalState] = static_ ? 0.0
                                    : rt::hydraulicForceRate(t.strut, t.valve, a.hydraulicForce,
                                                             a.strut.lengthPerAngle * a.rate);
    } else if (static_) {
      // The static equilibrium of the spring against the belt, without friction.
      dy[coordinates_ + t.coordinate] = rt::coordinateAcceleration(t.inertia, a.other, 0.0);
    } else {
      dy[coordinates_ + t.coordinate] = rt::frictionArmAcceleration(
          t.arm, t.inertia, a.other, rt::frictionTorque(t.friction, t.arm, t.intoBelt, a.other));
    }
  }
}

void InterpretedModel::guards(double t, const State& y, double* g) const {
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  for (std::size_t k = 0; k < spans_.size(); ++k) g[k] = rt::spanGuard(modes_[k], e.tension[k]);
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& tn = tensioners_[j];
    const rt::ArmState& a = e.arms[j];
    double* h = g + tn.firstGuard;
    if (tn.hydraulic) {
      *h++ = rt::valveGuard(tn.valve, a.hydraulicForce, a.strut.lengthPerAngle * a.rate);
    } else {
      *h++ = rt::frictionGuard(tn.friction, tn.arm, 0, tn.intoBelt, a.rate, a.other);
      *h++ = rt::frictionGuard(tn.friction, tn.arm, 1, tn.intoBelt, a.rate, a.other);
    }
    if (tn.hasStops) {
      *h++ = rt::stopGuard(tn.stops, tn.stop, 0, a.angle);
      *h++ = rt::stopGuard(tn.stops, tn.stop, 1, a.angle);
    }
    const Pulley& own = pulleys_[static_cast<std::size_t>(tn.pulley)];
    for (const int o : tn.contacts)
      *h++ = rt::contactGuard(e.center[static_cast<std::size_t>(tn.pulley)],
                              e.center[static_cast<std::size_t>(o)],
                              own.radius + pulleys_[static_cast<std::size_t>(o)].radius);
    for (const ir::Tensioner::Clearance& c : tn.clearances) {
      const std::size_t k = static_cast<std::size_t>(c.span);
      const std::size_t from = static_cast<std::size_t>(spans_[k].from);
      const std::size_t other = static_cast<std::size_t>(c.pulley);
      *h++ = rt::clearanceGuard(
          e.center[from], pulleys_[from].signedRadius, unit(e, k),
          spans_[k].moves ? e.partials[k].length : spans_[k].parameters.length, e.center[other],
          pulleys_[other].radius);
    }
  }
}

std::string InterpretedModel::guardName(int k) const {
  if (k < static_cast<int>(spans_.size()))
    return rt::spanGuardName(spans_[static_cast<std::size_t>(k)].name,
                             modes_[static_cast<std::size_t>(k)]);
  for (const Tensioner& t : tensioners_) {
    const int local = k - t.firstGuard;
    if (local < 0 || local >= t.guardCount()) continue;
    const rt::ArmGuard g = t.guard(local);
    switch (g.kind) {
      case rt::ArmGuardKind::Clearance: {
        const ir::Tensioner::Clearance& c = t.clearances[static_cast<std::size_t>(g.index)];
        return rt::clearanceGuardName(spans_[static_cast<std::size_t>(c.span)].name,
                                      pulleys_[static_cast<std::size_t>(c.pulley)].name);
      }
      case rt::ArmGuardKind::Contact:
        return rt::contactGuardName(
            pulleys_[static_cast<std::size_t>(t.pulley)].name,
            pulleys_[static_cast<std::size_t>(t.contacts[static_cast<std::size_t>(g.index)])].name);
      case rt::ArmGuardKind::Stop:
        return rt::stopGuardName(t.name, t.stop, g.index);
      case rt::ArmGuardKind::FrictionOrValve:
        return t.hydraulic ? rt::valveGuardName(t.name, t.valve)
                           : rt::frictionGuardName(t.name, t.arm, g.index);
    }
  }
  return "guard " + std::to_string(k);
}

void InterpretedModel::switchModes(const std::vector<int>& fired, double t, State& y) {
  halt_.clear();  // says whether this switch ends the simulation
  const int spanCount = static_cast<int>(spans_.size());
  for (const int k : fired) {
    if (k < spanCount)
      modes_[static_cast<std::size_t>(k)] = rt::otherSpanMode(modes_[static_cast<std::size_t>(k)]);
  }
  for (Tensioner& tn : tensioners_) {
    for (const int k : fired) {
      const int local = k - tn.firstGuard;
      if (local < 0 || local >= tn.guardCount()) continue;
      const rt::ArmGuard g = tn.guard(local);
      if (g.kind == rt::ArmGuardKind::Clearance) {
        const ir::Tensioner::Clearance& c = tn.clearances[static_cast<std::size_t>(g.index)];
        halt_ = rt::clearanceMessage(
            tn.name, spans_[static_cast<std::size_t>(c.span)].name,
            pulleys_[static_cast<std::size_t>(c.pulley)].name, tn.nominalAngle + y[tn.coordinate], t,
            c.otherTensioner < 0 ? std::string_view()
                                 : ir_.tensioners[static_cast<std::size_t>(c.otherTensioner)].name);
      } else if (g.kind == rt::ArmGuardKind::Contact) {
        const int other = tn.contacts[static_cast<std::size_t>(g.index)];
        halt_ = rt::contactMessage(tn.name, pulleys_[static_cast<std::size_t>(tn.pulley)].name,
                                   pulleys_[static_cast<std::size_t>(other)].name,
                                   tn.nominalAngle + y[tn.coordinate], t);
      } else if (g.kind == rt::ArmGuardKind::Stop) {
        tn.stop = rt::switchStop(tn.stop, g.index);
      } else if (tn.hydraulic) {
        tn.valve = rt::switchValve(tn.valve);
        if (tn.valve == rt::ValveMode::Open) y[tn.internalState] = 0.0;
      } else if (tn.arm == rt::ArmMode::Stuck) {
        tn.arm = g.index == 0 ? rt::ArmMode::SlidingIn : rt::ArmMode::SlidingOut;
      } else {
        // Sliding came to rest: from here the arm sticks or slides back.
        y[coordinates_ + tn.coordinate] = 0.0;
        tn.arm = rt::ArmMode::Stuck;
      }
    }
  }
  // An arm that came to rest sticks only if friction can hold it.
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    Tensioner& tn = tensioners_[j];
    if (!tn.hydraulic && tn.arm == rt::ArmMode::Stuck && y[coordinates_ + tn.coordinate] == 0.0)
      tn.arm = rt::modeAtRest(tn.friction, tn.intoBelt, e.arms[j].other);
  }
}

void InterpretedModel::resetModes(double t, const State& y) {
  Evaluation& e = scratch_;
  halt_.clear();
  for (Tensioner& tn : tensioners_) {
    const double angle = tn.nominalAngle + y[tn.coordinate];
    if (tn.hasStops) tn.stop = rt::stopModeOf(tn.stops, angle);
  }
  evaluate(t, y, e);
  for (std::size_t k = 0; k < spans_.size(); ++k) modes_[k] = rt::spanModeOf(e.tension[k]);
  evaluate(t, y, e);  // the arm torques with the span modes just set
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    Tensioner& tn = tensioners_[j];
    const rt::ArmState& a = e.arms[j];
    if (tn.hydraulic)
      tn.valve = rt::valveModeOf(a.hydraulicForce, a.strut.lengthPerAngle * a.rate);
    else
      tn.arm = rt::modeOfRate(tn.friction, tn.intoBelt, a.rate, a.other);
  }
}

void InterpretedModel::outputs(double t, const State& y, double* values) const {
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  std::size_t column = 0;
  values[column++] = crankSpeed_ * t + e.crank.angle;
  for (const Pulley& p : pulleys_) {
    const double rate = p.prescribed ? e.crank.rate : y[coordinates_ + p.coordinate];
    values[column++] = p.nominalSpeed + rate;
  }
  for (std::size_t k = 0; k < spans_.size(); ++k) values[column++] = force(e, static_cast<int>(k));
  const double centrifugal = massPerLength_ * beltSpeed_ * beltSpeed_;
  for (const Pulley& p : pulleys_) {
    const std::size_t in = static_cast<std::size_t>(p.arriving);
    const std::size_t out = static_cast<std::size_t>(p.leaving);
    values[column++] =
        rt::hubLoad(force(e, p.arriving), unit(e, in).x, unit(e, in).y, force(e, p.leaving),
                    unit(e, out).x, unit(e, out).y, centrifugal);
  }
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& tn = tensioners_[j];
    const rt::ArmState& a = e.arms[j];
    values[column++] = a.angle;
    values[column++] = rt::armDisplacement(tn.armLength, tn.intoBelt, a.angle, tn.nominalAngle);
    values[column++] = a.belt;
    values[column++] =
        tn.hydraulic ? a.strutForce + a.hydraulicForce : (tn.arm == rt::ArmMode::Stuck ? 1.0 : 0.0);
  }
}

double InterpretedModel::energy(double t, const State& y) const {
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  double energy = 0;
  for (const Pulley& p : pulleys_) {
    if (p.prescribed) continue;
    const double rate = y[coordinates_ + p.coordinate];
    energy += 0.5 * p.inertia * rate * rate;
  }
  for (std::size_t k = 0; k < spans_.size(); ++k)
    energy += rt::spanStrainEnergy(spans_[k].parameters, e.stretch[k]);
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& tn = tensioners_[j];
    const rt::ArmState& a = e.arms[j];
    energy += 0.5 * tn.inertia * a.rate * a.rate;
    if (tn.hasStops) energy += rt::stopEnergy(tn.stops, tn.stop, a.angle);
    if (tn.hydraulic)
      energy += rt::strutSpringEnergy(tn.strut, a.strut.length) +
                rt::hydraulicEnergy(tn.strut, tn.valve, a.hydraulicForce);
    else
      energy +=
          rt::springEnergy(tn.springTorque, tn.springRate, tn.intoBelt, a.angle, tn.nominalAngle);
  }
  return energy;
}

double InterpretedModel::dissipatedPower(double t, const State& y) const {
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  double power = 0;
  for (std::size_t k = 0; k < spans_.size(); ++k)
    power += rt::spanDissipation(spans_[k].parameters, modes_[k], e.stretch[k], e.stretchRate[k]);
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& tn = tensioners_[j];
    const rt::ArmState& a = e.arms[j];
    if (tn.hasStops) power += rt::stopDissipation(tn.stops, tn.stop, a.angle, a.rate);
    power += tn.hydraulic ? rt::hydraulicDissipation(tn.strut, tn.valve, a.hydraulicForce)
                          : rt::frictionDissipation(tn.friction, tn.arm, a.rate);
  }
  return power;
}

std::string InterpretedModel::infeasibility(double t, const State& y) const {
  Evaluation& e = scratch_;
  evaluate(t, y, e);
  for (std::size_t j = 0; j < tensioners_.size(); ++j) {
    const Tensioner& tn = tensioners_[j];
    const std::size_t own = static_cast<std::size_t>(tn.pulley);
    std::vector<rt::PulleyDisc> others;
    for (std::size_t i = 0; i < pulleys_.size(); ++i)
      if (i != own) others.push_back({pulleys_[i].name, e.center[i], pulleys_[i].radius});
    const std::string why =
        rt::armInfeasibility(tn.name, tn.hasStops ? &tn.stops : nullptr, e.arms[j].angle,
                             {pulleys_[own].name, e.center[own], pulleys_[own].radius}, others);
    if (!why.empty()) return why;
  }
  return {};
}

}  // namespace beltc::interp

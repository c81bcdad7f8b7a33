// The crank's excitation (physics.md §8): engine orders, their amplitudes
// and phases constant or over speed, or one measured engine cycle as a
// periodic spline; and the crank's motion from it, frozen at its t = 0
// position in the static equilibrium.
#include "beltc/runtime/format.hpp"
#include "compiler/elements/equations.hpp"

namespace beltc::eq {

namespace {

// "2", "0_5": an engine order as part of an identifier.
std::string orderName(double order) {
  std::string s = rt::roundTrip(order);
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}

}  // namespace

const ir::Excitation* ExcitationEquations::excitation() const {
  const int e = m_.excitation;
  return e >= 0 ? &m_.excitations[static_cast<std::size_t>(e)] : nullptr;
}

NodeId ExcitationEquations::speedDependent(const std::string& name, const ir::SpeedDependent& v,
                                           const char* unit) {
  if (!v.isTable) return ref(b_.constant(name, v.constant, unit));
  const SlotId speeds = b_.constant(name + "Speeds", realList(v.table.keys), "rad/s");
  const SlotId values = b_.constant(name + "Values", realList(v.table.values), unit);
  return call(Kernel::InterpolateClamped, {ref(speeds), ref(values), ref(p_.crankSpeed)});
}

void ExcitationEquations::constants(SlotId cycleAngle) {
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
                                    "excitation " + e->name + "): one engine cycle from " + s.file +
                                        " (content hash " + s.fileHash +
                                        "): crank angle deviation over the nominal crank angle");
  const SlotId deviation = b_.constant("kSeriesDeviation", realList(s.deviation), "rad");
  series_ = b_.constant("series_",
                        call(Kernel::MakeSpline, {ref(angles), ref(deviation), ref(cycleAngle)}));
}

void ExcitationEquations::operatingPoint(Block& op) {
  if (!harmonicOrders_.empty()) {
    std::vector<NodeId> items;
    for (std::size_t i = 0; i < harmonicOrders_.size(); ++i)
      items.push_back(call(Kernel::Harmonic,
                           {num(harmonicOrders_[i]), harmonicAmplitudes_[i], harmonicPhases_[i]}));
    harmonics_ = b_.slot("harmonics_", Type::HarmonicList, Storage::Parameter, "",
                         "the engine orders at this speed");
    b_.set(op, harmonics_, b_.list(Type::HarmonicList, std::move(items)));
  }
}

// An analysis without excitation (`excitation = none`) has the crank turn
// uniformly, as a drive without one does.
NodeId ExcitationEquations::unlessUniform(NodeId uniform, NodeId excited) {
  if (p_.uniformCrank < 0) return excited;
  return b_.select(ref(p_.uniformCrank), uniform, excited);
}

NodeId ExcitationEquations::crankMotion() {
  const ir::Excitation* e = excitation();
  const NodeId uniform = call(Kernel::FrozenCrank, {num(0.0)});
  if (!e) return uniform;
  const auto at = [&](NodeId time) {
    return e->kind == ir::Excitation::Kind::Orders
               ? call(Kernel::OrderExcitation, {ref(harmonics_), ref(p_.crankSpeed), time})
               : call(Kernel::SeriesExcitation, {ref(series_), ref(p_.crankSpeed), time});
  };
  return unlessUniform(
      uniform,
      b_.select(isStatic(), call(Kernel::FrozenCrank, {call(Kernel::CrankAngle, {at(num(0.0))})}),
                at(ref(p_.time))));
}

NodeId ExcitationEquations::crankAcceleration() {
  const ir::Excitation* e = excitation();
  if (!e) return num(0.0);
  return unlessUniform(num(0.0),
                       b_.select(isStatic(), num(0.0),
                                 e->kind == ir::Excitation::Kind::Orders
                                     ? call(Kernel::OrderAcceleration,
                                            {ref(harmonics_), ref(p_.crankSpeed), ref(p_.time)})
                                     : call(Kernel::SeriesAcceleration,
                                            {ref(series_), ref(p_.crankSpeed), ref(p_.time)})));
}

}  // namespace beltc::eq

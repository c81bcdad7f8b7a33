// An excitation: the crank's rotation deviation as engine orders, a degree of
// cyclic irregularity, or a measured cycle (physics.md §8; the measured cycle
// is read in timeseries.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/suggest.hpp"
#include "compiler/elements/element.hpp"
#include "compiler/timeseries.hpp"

namespace beltc::elements::excitation {

using rt::didYouMean;

const ElementSchema& schema() {
  static const ElementSchema s{
      "excitation",
      {
          {.key = "strokes",
           .sign = Bound::Sign::Positive,
           .fallback = "`4`",
           .meaning = "`2` or `4`: the engine cycle is `strokes / 2` crank revolutions"},
          {.key = "irregularity",
           .shape = ValueShape::QuantityOrTable,
           .sign = Bound::Sign::NonNegative,
           .fallback = "none",
           .meaning = "a degree of cyclic irregularity δ = (ω_max − ω_min)/ω_mean, with "
                      "`order`: one order of amplitude δ/(2k), phase 0",
           .keywords = {"speed"}},
          {.key = "order",
           .sign = Bound::Sign::Positive,
           .fallback = "with `irregularity`: required",
           .example = "order = 2",
           .meaning = "the engine order k of an `irregularity`"},
      }};
  return s;
}

const ElementSchema& orderSchema() {
  static const ElementSchema s{"`order N` block",
                               {
                                   {.key = "amplitude",
                                    .shape = ValueShape::QuantityOrTable,
                                    .unit = "deg",
                                    .sign = Bound::Sign::NonNegative,
                                    .example = "amplitude = 1.4 deg",
                                    .meaning = "peak crank angle deviation A_k of the order",
                                    .keywords = {"speed"}},
                                   {.key = "phase",
                                    .shape = ValueShape::QuantityOrTable,
                                    .unit = "deg",
                                    .fallback = "`0 deg`",
                                    .meaning = "its phase φ_k",
                                    .keywords = {"speed"}},
                               }};
  return s;
}

namespace {

constexpr double kPi = std::numbers::pi;

// Orders beyond the hundreds are no engine's; the excitation kernel counts
// half orders in an int.
constexpr double kMaxOrder = 1000;

// A number (or a table over speed) as the property's schema says.
std::optional<ir::SpeedDependent> speedDependent(PropertyReader& r, const ast::Property& p) {
  ir::SpeedDependent v;
  if (p.value && std::holds_alternative<ast::TableValue>(p.value->kind)) {
    TableOver over{};
    auto t = r.table(p, over);
    if (!t) return std::nullopt;
    v.isTable = true;
    v.table = std::move(*t);
    return v;
  }
  const auto value = r.quantity(p.key);
  if (!value) return std::nullopt;
  v.constant = *value;
  return v;
}

// An order is at most kMaxOrder and repeats over one engine cycle
// (strokes / 2 crank revolutions): a multiple of 0.5 for a four-stroke
// engine, whole for a two-stroke one; otherwise the recorded cycles would not
// hold whole periods. False (and an error) if not.
bool checkOrderValue(double order, const std::string& text, const Location& where, int strokes,
                     Diagnostics& diagnostics) {
  if (order > kMaxOrder) {
    diagnostics.report(
        Code::OutOfRange, where,
        "engine orders go up to " + rt::formatWhole(kMaxOrder) + "; `" + text + "` is not one");
    return false;
  }
  const double perCycle = order * strokes / 2;  // periods per engine cycle
  if (std::abs(perCycle - std::round(perCycle)) <= 1e-9) return true;
  diagnostics.report(Code::OutOfRange, where,
                     strokes == 4 ? "engine orders of a four-stroke engine are multiples of 0.5 "
                                    "(one engine cycle is two crank revolutions); `" +
                                        text + "` is not"
                                  : "engine orders of a two-stroke engine are whole numbers "
                                    "(one engine cycle is one crank revolution); `" +
                                        text + "` is not");
  return false;
}

void checkOrder(const ast::Declaration& d, const ast::Block& b, ir::Excitation& e,
                Diagnostics& diagnostics) {
  const auto* q = std::get_if<ast::Quantity>(&b.argument.kind);
  ir::Harmonic h;
  h.location = b.kindLocation;
  if (!q || !q->unit.empty() || !(q->number > 0)) {
    diagnostics.report(Code::OutOfRange, b.argument.location,
                       "an engine order is a positive plain number, e.g. `order 2` or `order 1.5`");
  } else {
    h.order = q->number;
    checkOrderValue(h.order, q->numberText, b.argument.location, e.strokes, diagnostics);
    for (const ir::Harmonic& other : e.harmonics) {
      if (other.order == h.order) {
        diagnostics.report(
            Code::DuplicateProperty, b.argument.location,
            "order " + q->numberText + " is given twice in " + describeDeclaration(d));
        diagnostics.note(other.location, "first given here");
      }
    }
  }
  PropertyReader r(
      "`order " + (q ? q->numberText : std::string("?")) + "` of " + describeDeclaration(d),
      propertiesOf(b), b.location, diagnostics, orderSchema());
  if (const ast::Property* a = r.find("amplitude")) {
    if (auto v = speedDependent(r, *a)) h.amplitude = *v;
  } else {
    r.missing("amplitude");
  }
  if (const ast::Property* p = r.find("phase")) {
    if (auto v = speedDependent(r, *p)) h.phase = *v;
  }
  r.finish();
  e.harmonics.push_back(std::move(h));
}

// A degree of cyclic irregularity delta = (w_max - w_min) / w_mean, with a
// single order k: the angle amplitude is delta / (2 k) (physics.md §8).
void checkIrregularity(PropertyReader& r, const ast::Property& p, ir::Excitation& e) {
  Diagnostics& diagnostics = r.diagnostics();
  const auto order = r.quantity("order");
  auto delta = speedDependent(r, p);
  diagnostics.report(Code::IrregularityOnly, p.keyLocation,
                     "a degree of cyclic irregularity implies a single engine order with phase "
                     "0; give `order N { amplitude = ...  phase = ... }` blocks if the Fourier "
                     "coefficients are known");
  if (!order) return;
  const ast::Property* o = r.find("order");
  if (!checkOrderValue(*order, rt::roundTrip(*order),
                       o->value ? o->value->location : o->keyLocation, e.strokes, diagnostics) ||
      !delta)
    return;
  ir::Harmonic h;
  h.order = *order;
  h.location = p.keyLocation;
  h.amplitude = *delta;
  const double scale = 1.0 / (2.0 * *order);
  h.amplitude.constant *= scale;
  for (double& v : h.amplitude.table.values) v *= scale;
  e.harmonics.push_back(std::move(h));
}

}  // namespace

void check(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, schema());
  ir::Excitation e;
  e.name = d.name;
  e.location = d.nameLocation;
  int strokes = 4;
  if (const auto s = r.quantity("strokes")) {
    if (*s != 2 && *s != 4) {
      c.diagnostics.report(Code::OutOfRange, r.find("strokes")->value->location,
                           "`strokes` is 2 or 4 (a two- or four-stroke engine)");
    } else {
      strokes = static_cast<int>(*s);
    }
  }
  e.strokes = strokes;
  const double cycleAngle = strokes == 4 ? 4 * kPi : 2 * kPi;

  std::vector<const ast::Block*> orderBlocks, seriesBlocks;
  for (const ast::Block* b : blocksOf(d)) {
    if (b->kind == "order")
      orderBlocks.push_back(b);
    else if (b->kind == "timeseries")
      seriesBlocks.push_back(b);
    else
      c.diagnostics.report(Code::UnknownProperty, b->kindLocation,
                           describeDeclaration(d) + " has no block `" + b->kind + "`" +
                               didYouMean(b->kind, {"order", "timeseries"}) +
                               " (use `order 2 { ... }` or `timeseries \"file.csv\" { ... }`)");
  }
  const ast::Property* irregularity = r.find("irregularity");
  const int forms = (!orderBlocks.empty()) + (!seriesBlocks.empty()) + (irregularity != nullptr);
  if (forms == 0) {
    c.diagnostics.report(Code::MissingProperty, d.closeLocation,
                         describeDeclaration(d) +
                             " needs engine orders (`order 2 { amplitude = 1 deg }`), a time "
                             "series (`timeseries \"crank.csv\" { ... }`) or an `irregularity`");
  } else if (forms > 1) {
    c.diagnostics.report(Code::ConflictingProperties, d.nameLocation,
                         describeDeclaration(d) +
                             " mixes engine orders, a time series and an irregularity; give one");
  }
  if (seriesBlocks.size() > 1) {
    c.diagnostics.report(Code::SecondDeclaration, seriesBlocks[1]->kindLocation,
                         "an excitation has one time series");
  }

  if (irregularity) {
    if (!r.has("order")) r.missing("order");
    checkIrregularity(r, *irregularity, e);
  } else if (const ast::Property* o = r.find("order")) {
    c.diagnostics.report(Code::ConflictingProperties, o->keyLocation,
                         "`order = ...` goes with `irregularity`; for engine orders write blocks "
                         "such as `order 2 { amplitude = 1.4 deg  phase = 0 deg }`");
  }
  for (const ast::Block* b : orderBlocks) checkOrder(d, *b, e, c.diagnostics);
  // The excitation kernel takes the orders in increasing order.
  std::stable_sort(e.harmonics.begin(), e.harmonics.end(),
                   [](const ir::Harmonic& a, const ir::Harmonic& b) { return a.order < b.order; });
  if (!seriesBlocks.empty()) {
    e.kind = ir::Excitation::Kind::TimeSeries;
    if (auto series = readTimeSeries(*seriesBlocks.front(), cycleAngle, c.options.baseDirectory,
                                     c.sources, c.diagnostics))
      e.series = std::move(*series);
  }
  r.finish();
  c.model.excitations.push_back(std::move(e));
}

// Every excitation drives a pulley or a rotor (the crank's hub).
void resolved(CheckContext& c) {
  std::vector<bool> used(c.model.excitations.size(), false);
  for (const ir::Pulley& p : c.model.pulleys)
    if (p.excitation >= 0) used[static_cast<std::size_t>(p.excitation)] = true;
  for (const ir::Rotor& r : c.model.rotors)
    if (r.excitation >= 0) used[static_cast<std::size_t>(r.excitation)] = true;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (used[i]) continue;
    c.diagnostics.report(Code::UnusedElement, c.model.excitations[i].location,
                         "excitation `" + c.model.excitations[i].name +
                             "` is not used: no pulley or rotor is `driven by` it");
  }
}

}  // namespace beltc::elements::excitation

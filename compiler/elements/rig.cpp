// A test rig: a tensioner on its own, its pulley moved sinusoidally along a
// direction at each amplitude and frequency, the force on the pulley
// recorded (physics.md §9; the rig's mapping).
#include <cmath>

#include "beltc/runtime/output.hpp"
#include "compiler/elements/element.hpp"

namespace beltc::elements::rig {

const ElementSchema& schema() {
  static const ElementSchema s = [] {
    ElementSchema schema{
        "rig",
        {
            {.key = "tensioner",
             .shape = ValueShape::Name,
             .example = "tensioner = Tensioner",
             .meaning = "the tensioner under test"},
            {.key = "direction",
             .unit = "deg",
             .fallback = "in a drive: the direction in which the pulley moves into the belt; "
                         "in a rig-only file: required",
             .example = "direction = 0 deg",
             .meaning = "the axis of the motion, in the sense in which the tensioner presses "
                        "its pulley"},
            {.key = "amplitude",
             .shape = ValueShape::QuantityOrList,
             .unit = "mm",
             .sign = Bound::Sign::Positive,
             .least = 1e-6,
             .most = 0.1,
             .range = "a rig's amplitude",
             .example = "amplitude = [0.5, 1, 2] mm",
             .meaning = "peak displacement (the result files name it to 0.001 mm)"},
            {.key = "frequency",
             .shape = ValueShape::QuantityOrList,
             .unit = "Hz",
             .sign = Bound::Sign::Positive,
             .least = 0.01,
             .most = 1e4,
             .range = "a rig's frequency",
             .example = "frequency = [2, 10] Hz",
             .meaning = "frequency of the motion (to 0.001 Hz); every amplitude is run at "
                        "every frequency"},
            {.key = "settle",
             .unit = "cycles",
             .sign = Bound::Sign::NonNegative,
             .fallback = "`2 cycles`",
             .meaning = "periods of the motion run before recording",
             .noun = "periods of the motion"},
            {.key = "record",
             .unit = "cycles",
             .sign = Bound::Sign::Positive,
             .fallback = "`1 cycles`",
             .meaning = "periods of the motion recorded",
             .noun = "periods of the motion"},
            {.key = "samples",
             .sign = Bound::Sign::Positive,
             .fallback = "`200`",
             .meaning = "samples per period, a whole number from 8 to 100000"},
        }};
    for (PropertySchema& p : toleranceProperties("`1e-8`", "`1e-6`",
                                                 "of the integrator of the hydraulic damper "
                                                 "force (N)"))
      schema.properties.push_back(p);
    return schema;
  }();
  return s;
}

namespace {

// A quantity or a list of them, each positive. `label` names a value in the
// result files (to 0.001 of `unit`): two values with the same label are one
// listed twice.
std::vector<double> positiveList(PropertyReader& r, CheckContext& c, std::string_view key,
                                 std::string (*label)(double)) {
  std::vector<double> values;
  const ast::Property* p = r.find(key);
  if (!p) {
    r.missing(key);
    return values;
  }
  const PropertySchema& schema = r.schema(key);
  const Dimension d = schema.dimension();
  const Bound bound = schema.bound();
  const std::string what = "`" + std::string(key) + "`";
  if (const auto* q = p->value ? std::get_if<ast::Quantity>(&p->value->kind) : nullptr) {
    if (auto v = toSI(*q, d, what, c.diagnostics);
        v && checkBound(*v, bound, *q, what, c.diagnostics))
      values.push_back(*v);
  } else if (const auto* list = p->value ? std::get_if<ast::ListValue>(&p->value->kind) : nullptr) {
    std::set<std::string> labels;
    for (const ast::Quantity& item : list->items) {
      const auto v = toSI(item, d, what, c.diagnostics, &list->unit);
      if (!v || !checkBound(*v, bound, item, what, c.diagnostics)) continue;
      if (!c.listedTwice(values, labels, *v, label, item, key, schema.unit)) values.push_back(*v);
    }
  } else {
    r.wrongKind(*p, describe(d) + " or a list of them");
  }
  return values;
}

}  // namespace

void check(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, schema());
  const std::size_t index = c.model.rigs.size();
  ir::Rig rig;
  rig.name = d.name;
  rig.location = d.nameLocation;
  if (const auto t = r.name("tensioner"))
    c.refer("tensioner", *t, [&c, index, location = t->location](int tensioner) {
      const ir::Tensioner& under = c.model.tensioners[static_cast<std::size_t>(tensioner)];
      if (under.locked) {
        c.diagnostics.report(Code::ConflictingProperties, location,
                             "tensioner `" + under.name + "` is locked; a rig moves its arm");
        c.diagnostics.note(under.location, "the locked tensioner");
        return;
      }
      c.model.rigs[index].tensioner = tensioner;
    });
  else
    r.missing("tensioner");
  if (const auto direction = r.quantity("direction")) {
    rig.direction = *direction;
    rig.directionGiven = true;
  } else if (c.model.rigOnly && !r.has("direction")) {
    r.missing("direction");
  }
  rig.amplitudes =
      positiveList(r, c, "amplitude", [](double metres) { return rt::decimalLabel(1e3 * metres); });
  rig.frequencies =
      positiveList(r, c, "frequency", [](double hertz) { return rt::decimalLabel(hertz); });
  if (const auto settle = r.quantity("settle")) rig.settlePeriods = *settle;
  if (const auto record = r.quantity("record")) rig.recordPeriods = *record;
  if (const auto samples = r.quantity("samples")) {
    if (*samples < 8 || *samples > 1e5 || *samples != std::floor(*samples))
      c.diagnostics.report(
          Code::OutOfRange, r.find("samples")->value->location,
          "`samples` (per period of the motion) is a whole number from 8 to 100000");
    else
      rig.samplesPerPeriod = static_cast<int>(*samples);
  }
  c.readTolerances(r, rig.relativeTolerance, rig.absoluteTolerance);
  const double rows = (rig.settlePeriods + rig.recordPeriods) * rig.samplesPerPeriod;
  if (rows > kMaxOutputSamples)
    c.diagnostics.report(Code::LimitExceeded, d.nameLocation,
                         "rig `" + d.name + "` would sample more than " +
                             std::to_string(static_cast<long>(kMaxOutputSamples)) +
                             " times per test condition");
  c.noBlocks(d);
  r.finish();
  c.model.rigs.push_back(std::move(rig));
}

}  // namespace beltc::elements::rig

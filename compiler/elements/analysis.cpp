// An analysis: the operating points (engine speeds) to run, how long to
// settle and record, the output interval and the integrator. The checks of
// the analyses against the excitation are the checker's (check.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/output.hpp"
#include "compiler/elements/element.hpp"
#include "compiler/results.hpp"

namespace beltc::elements::analysis {

const ElementSchema& schema() {
  static const ElementSchema s = [] {
    ElementSchema schema{
        "analysis",
        {
            {.key = "speed",
             .shape = ValueShape::Speeds,
             .unit = "rpm",
             .sign = Bound::Sign::Positive,
             .example = "speed = 800 rpm",
             .meaning = "engine speed: one speed, a list or a range; each operating point is a "
                        "run of its own from its static equilibrium (several run at once on "
                        "several cores, `--jobs`); speeds must differ by 0.001 rpm, the "
                        "precision of the result files' names"},
            {.key = "settle",
             .shape = ValueShape::Duration,
             .unit = "cycles",
             .sign = Bound::Sign::NonNegative,
             .fallback = "`20 cycles`",
             .meaning = "simulated before recording, to let the start transient decay"},
            {.key = "record",
             .shape = ValueShape::Duration,
             .unit = "cycles",
             .sign = Bound::Sign::Positive,
             .fallback = "`2 cycles`",
             .meaning = "recorded for the results"},
            {.key = "output every",
             .unit = "s",
             .sign = Bound::Sign::Positive,
             .least = 1e-7,
             .most = 10,
             .range = "an output interval",
             .fallback = "`0.1 ms`",
             .meaning = "interval of the time series (from dense output, not forced steps); "
                        "the summary's minima, maxima and means come from these samples, so at "
                        "least 10 per period of the highest engine order are needed (fewer: "
                        "warning W406; longer than the recording: error E405)"},
            {.key = "integrator",
             .shape = ValueShape::Keyword,
             .fallback = "`dopri5`",
             .meaning = "`dopri5`: Dormand–Prince 5(4); `bulirsch_stoer`: Gragg–Bulirsch–Stoer; "
                        "`cvode`: SUNDIALS BDF",
             .keywords = {"dopri5", "bulirsch_stoer", "cvode"}},
            {.key = "excitation",
             .shape = ValueShape::Keyword,
             .fallback = "the crank's",
             .meaning = "`none`: the crank turns uniformly in this analysis, its excitation "
                        "left out (the drive at rest in its nominal motion, in the same file)",
             .keywords = {"none"}},
            {.key = "modes",
             .shape = ValueShape::Keyword,
             .fallback = "`false`",
             .meaning = "`true`: `beltc run` and `beltc sim` also write the linear modes of its "
                        "operating points, the Campbell diagram and the resonance speeds "
                        "(modes.csv, campbell.csv, modes.json in the results directory, as "
                        "`beltc modes` finds them: docs/modes.md)",
             .keywords = {"false", "true"}},
        }};
    for (PropertySchema& p : toleranceProperties(
             "`1e-6`", "`1e-8`", "of the integrator, on the state in SI units (rad, rad/s)"))
      schema.properties.push_back(p);
    return schema;
  }();
  return s;
}

namespace {

constexpr double kPi = std::numbers::pi;

// "12000 operating points" (a count too large to be exact in three digits).
std::string operatingPoints(double count) {
  return rt::formatWhole(count) + " operating points";
}

std::vector<double> speeds(const ast::Property& p, PropertyReader& r, CheckContext& c) {
  std::vector<double> result;
  const std::string what = "`speed`";
  const Dimension d = r.schema("speed").dimension();
  const Bound bound = r.schema("speed").bound();
  Diagnostics& diagnostics = c.diagnostics;
  if (!p.value) return result;
  if (const auto* q = std::get_if<ast::Quantity>(&p.value->kind)) {
    if (auto v = toSI(*q, d, what, diagnostics); v && checkBound(*v, bound, *q, what, diagnostics))
      result.push_back(*v);
  } else if (const auto* list = std::get_if<ast::ListValue>(&p.value->kind)) {
    std::set<std::string> labels;
    for (const ast::Quantity& item : list->items) {
      if (!item.unit.empty() && !list->unit.empty()) {
        diagnostics.report(Code::DimensionMismatch, item.unit.location,
                           "give the unit either after each speed or once after `]`, not both");
        continue;
      }
      if (auto v = toSI(item, d, what, diagnostics, &list->unit);
          v && checkBound(*v, bound, item, what, diagnostics)) {
        if (!c.listedTwice(result, labels, *v, rt::speedLabel, item, "speed", "rpm"))
          result.push_back(*v);
      }
    }
  } else if (const auto* range = std::get_if<ast::RangeValue>(&p.value->kind)) {
    const auto from = toSI(range->from, d, what, diagnostics);
    const auto to = toSI(range->to, d, what, diagnostics);
    if (!range->step) {
      diagnostics.report(Code::MissingProperty, p.value->location,
                         "a range of speeds needs a step, e.g. `630 rpm .. 1700 rpm step 50 rpm`");
      return result;
    }
    const auto step = toSI(*range->step, d, "the step of `speed`", diagnostics);
    if (!from || !to || !step) return result;
    if (!checkBound(*from, bound, range->from, what, diagnostics)) return result;
    if (!checkBound(*step, bound, *range->step, "the step of `speed`", diagnostics)) return result;
    if (*to < *from) {
      diagnostics.report(Code::OutOfRange, range->to.location, "the range ends below its start");
      return result;
    }
    const double count = std::floor((*to - *from) / *step * (1 + 1e-12)) + 1;
    if (count > kMaxOperatingPoints) {
      diagnostics.report(Code::LimitExceeded, p.value->location,
                         "this range gives " + operatingPoints(count) + "; at most " +
                             std::to_string(kMaxOperatingPoints) + " are allowed");
      return result;
    }
    for (long i = 0; i < static_cast<long>(count); ++i) {
      result.push_back(*from + static_cast<double>(i) * *step);
      if (i > 0 && rt::speedLabel(result[result.size() - 2]) == rt::speedLabel(result.back())) {
        diagnostics.report(Code::OutOfRange, range->step->location,
                           "the step is too small to tell the result files apart (their names "
                           "give the speed to 0.001 rpm)");
        result.clear();
        return result;
      }
    }
  } else {
    r.wrongKind(p,
                "a speed, a list `[630, 800] rpm` or a range `630 rpm .. 1700 rpm step 100 rpm`");
  }
  if (result.size() > static_cast<std::size_t>(kMaxOperatingPoints)) {
    diagnostics.report(Code::LimitExceeded, p.value->location,
                       "this list gives " + operatingPoints(static_cast<double>(result.size())) +
                           "; at most " + std::to_string(kMaxOperatingPoints) + " are allowed");
    result.clear();
  }
  return result;
}

ir::Duration duration(PropertyReader& r, std::string_view key, ir::Duration fallback) {
  bool inCycles = true;
  const auto v = r.duration(key, inCycles);
  if (!v) return fallback;
  return {*v, inCycles};
}

// Long runs and huge outputs are errors, not hours of computing.
void checkLimits(const ast::Declaration& d, const ir::Analysis& a, Diagnostics& diagnostics) {
  for (const double speed : a.speeds) {
    const double cycleTime = 4 * kPi / speed;  // four-stroke; the stricter case
    const double settle = a.settle.inCycles ? a.settle.value : a.settle.value / cycleTime;
    const double record = a.record.inCycles ? a.record.value : a.record.value / cycleTime;
    const double recordTime = seconds(a.record, cycleTime);
    if (settle + record > kMaxCyclesPerOperatingPoint) {
      diagnostics.report(Code::LimitExceeded, d.nameLocation,
                         "analysis `" + d.name + "` simulates more than " +
                             std::to_string(static_cast<long>(kMaxCyclesPerOperatingPoint)) +
                             " engine cycles per operating point");
      return;
    }
    if (recordTime / a.outputInterval > kMaxOutputSamples) {
      diagnostics.report(Code::LimitExceeded, d.nameLocation,
                         "analysis `" + d.name + "` would write more than " +
                             std::to_string(static_cast<long>(kMaxOutputSamples)) +
                             " output rows per operating point; record less or output less often");
      return;
    }
  }
}

}  // namespace

void check(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, schema());
  ir::Analysis a;
  a.name = d.name;
  a.location = d.nameLocation;
  if (const ast::Property* s = r.find("speed")) {
    a.speeds = speeds(*s, r, c);
    const auto fastest = std::max_element(a.speeds.begin(), a.speeds.end());
    if (fastest != a.speeds.end() && *fastest > rt::kFastestEngine)
      c.diagnostics.report(Code::SpeedBeyondAnyEngine, s->value->location,
                           "a crank speed of " + rt::formatRpm(*fastest) +
                               " rpm is beyond any engine (road engines reach about 9 000 rpm, "
                               "racing engines 20 000 rpm); is the unit right?");
    a.speedLocation = s->value ? s->value->location : s->keyLocation;
  } else {
    r.missing("speed");
    a.speedLocation = d.closeLocation;
  }
  a.settle = duration(r, "settle", {20, true});
  a.record = duration(r, "record", {2, true});
  if (const auto dt = r.quantity("output every")) a.outputInterval = *dt;
  if (const auto k = r.keyword("integrator")) a.integrator = static_cast<ir::IntegratorKind>(*k);
  a.uniformCrank = r.keyword("excitation").has_value();
  a.modes = r.keyword("modes").value_or(0) == 1;
  c.readTolerances(r, a.relativeTolerance, a.absoluteTolerance);
  checkLimits(d, a, c.diagnostics);
  c.noBlocks(d);
  r.finish();
  c.model.analyses.push_back(std::move(a));
}

}  // namespace beltc::elements::analysis

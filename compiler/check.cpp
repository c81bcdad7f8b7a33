#include "compiler/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/output.hpp"
#include "beltc/runtime/suggest.hpp"
#include "compiler/elements/element.hpp"
#include "compiler/property_reader.hpp"
#include "compiler/results.hpp"
#include "compiler/timeseries.hpp"

namespace beltc {
using elements::CheckContext;
using elements::DeclarationKind;
using elements::withArticle;
using rt::didYouMean;
namespace {

constexpr double kPi = std::numbers::pi;

class Checker {
 public:
  Checker(const ast::Drive& drive, SourceManager& sources, Diagnostics& diagnostics,
          const CheckOptions& options)
      : drive_(drive), diagnostics_(diagnostics), context_(diagnostics, sources, options, model_) {
    context_.firstDefinition = [this](const ast::Declaration& d) { return isFirstDefinition(d); };
  }

  std::optional<ir::Model> run() {
    model_.name = drive_.name;
    collectNames();
    // A file of rigs and tensioners only tests tensioners on their own.
    const auto declares = [&](const char* kind) {
      return std::any_of(drive_.declarations.begin(), drive_.declarations.end(),
                         [&](const ast::Declaration& d) { return d.kind == kind; });
    };
    model_.rigOnly = declares("rig") && !declares("pulley") && drive_.routes.empty();
    for (const ast::Declaration& d : drive_.declarations)
      if (const DeclarationKind* kind = kindOf(d.kind)) kind->check(d, context_);
    resolveReferences();
    if (model_.rigOnly) {
      for (const ir::Analysis& a : model_.analyses)
        diagnostics_.report(Code::WrongValueKind, a.location,
                            "analysis `" + a.name +
                                "` needs a belt drive (a belt, pulleys and a "
                                "route); this file only has rigs");
      if (diagnostics_.hasErrors()) return std::nullopt;
      return std::move(model_);
    }
    if (!model_.belt.location.valid()) {
      diagnostics_.report(
          Code::MissingProperty, drive_.nameLocation,
          "drive `" + drive_.name +
              "` has no belt; declare one, e.g. "
              "`belt PK6 { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }`");
    }
    for (const DeclarationKind& kind : elements::declarationKinds())
      if (kind.resolved) kind.resolved(context_);
    checkRoute();
    checkSeriesSpeeds();
    checkSpeedsInTables();
    checkExcitationAtSpeeds();
    if (model_.analyses.empty() && model_.rigs.empty() && !diagnostics_.hasErrors()) {
      diagnostics_.report(Code::UnusedElement, drive_.nameLocation,
                          "drive `" + drive_.name + "` has no analysis; there is nothing to run");
    }
    if (diagnostics_.hasErrors()) return std::nullopt;
    return std::move(model_);
  }

 private:
  static const DeclarationKind* kindOf(const std::string& keyword) {
    for (const DeclarationKind& kind : elements::declarationKinds())
      if (kind.keyword == keyword) return &kind;
    return nullptr;
  }

  void collectNames() {
    std::vector<std::string> known;
    for (const DeclarationKind& kind : elements::declarationKinds()) known.push_back(kind.keyword);
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    for (const ast::Declaration& d : drive_.declarations) {
      if (!kindOf(d.kind)) {
        diagnostics_.report(Code::UnknownDeclaration, d.kindLocation,
                            "unknown kind of declaration `" + d.kind + "`" +
                                didYouMean(d.kind, known) + " (known: " + list + ")");
        continue;
      }
      if (d.name.front() == '_' || d.name.back() == '_' || d.name.find("__") != std::string::npos) {
        diagnostics_.report(Code::ReservedName, d.nameLocation,
                            "`" + d.name +
                                "`: names may not begin or end with `_` or contain "
                                "`__` (the generated code builds its identifiers with them)");
      }
      if (d.name.size() > kMaxNameLength) {
        diagnostics_.report(Code::ReservedName, d.nameLocation,
                            "a name has at most " + std::to_string(kMaxNameLength) +
                                " characters; this one has " + std::to_string(d.name.size()) +
                                " (result files are named after analyses and rigs)");
      }
      const auto [it, inserted] = names_.emplace(d.name, &d);
      if (!inserted) {
        diagnostics_.report(Code::DuplicateName, d.nameLocation,
                            "`" + d.name + "` is already defined");
        diagnostics_.note(it->second->nameLocation,
                          "first defined here, as " + it->second->kind + " `" + d.name + "`");
      }
    }
  }

  // Only the first declaration of a name is checked further.
  bool isFirstDefinition(const ast::Declaration& d) const {
    const auto it = names_.find(d.name);
    return it != names_.end() && it->second == &d;
  }

  // Each reference a kind left (a pulley `on` a tensioner, `driven by` an
  // excitation, a rig's tensioner) to a declaration of the kind it needs.
  void resolveReferences() {
    for (const CheckContext::Reference& r : context_.references) {
      std::string kinds;  // "pulley", "pulley or rotor"
      std::vector<std::string> names;
      for (const std::string& k : r.kinds) {
        kinds += (kinds.empty() ? "" : " or ") + k;
        for (std::string& n : namesOfKind(k)) names.push_back(std::move(n));
      }
      const ast::Declaration* d = lookup(r.name.name);
      if (!d) {
        diagnostics_.report(
            Code::UndefinedName, r.name.location,
            "no " + kinds + " named `" + r.name.name + "`" + didYouMean(r.name.name, names));
        continue;
      }
      const auto kind = std::find(r.kinds.begin(), r.kinds.end(), d->kind);
      if (kind == r.kinds.end()) {
        std::string meant;
        for (const std::string& k : r.kinds)
          meant += (meant.empty() ? "" : " or ") + withArticle(k);
        diagnostics_.report(Code::WrongValueKind, r.name.location,
                            "`" + r.name.name + "` is " + withArticle(d->kind) + ", not " + meant);
        diagnostics_.note(d->nameLocation, "defined here");
        continue;
      }
      // Its index among the checked declarations of its kind.
      int index = 0;
      for (const ast::Declaration& other : drive_.declarations) {
        if (&other == d) break;
        if (other.kind == d->kind && isFirstDefinition(other)) ++index;
      }
      r.bind(static_cast<int>(kind - r.kinds.begin()), index);
    }
  }

  // ----------------------------------------------------- references, route
  const ast::Declaration* lookup(const std::string& name) const {
    const auto it = names_.find(name);
    return it == names_.end() ? nullptr : it->second;
  }

  std::vector<std::string> namesOfKind(const std::string& kind) const {
    std::vector<std::string> names;
    for (const auto& [name, d] : names_)
      if (d->kind == kind) names.push_back(name);
    return names;
  }

  int pulleyIndex(const std::string& name) const {
    for (std::size_t i = 0; i < model_.pulleys.size(); ++i)
      if (model_.pulleys[i].name == name) return static_cast<int>(i);
    return -1;
  }

  void checkRoute() {
    if (drive_.routes.empty()) {
      diagnostics_.report(Code::RouteMissing, drive_.closeLocation,
                          "drive `" + drive_.name +
                              "` has no route; list the pulleys in the order the belt travels, "
                              "e.g. `route Crank -> Alternator -> WaterPump`");
      return;
    }
    for (std::size_t i = 1; i < drive_.routes.size(); ++i) {
      diagnostics_.report(Code::SecondRoute, drive_.routes[i].location, "a drive has one route");
      diagnostics_.note(drive_.routes[0].location, "the first route is here");
    }
    const ast::Route& route = drive_.routes[0];
    std::vector<ast::NameRef> entries = route.pulleys;
    // An explicit closure (`... -> Crank` when the route starts at Crank) is allowed.
    if (entries.size() >= 2 && entries.back().name == entries.front().name) entries.pop_back();
    std::map<std::string, Location> seen;
    bool ok = true;
    for (const ast::NameRef& ref : entries) {
      const ast::Declaration* d = lookup(ref.name);
      if (!d) {
        diagnostics_.report(
            Code::UndefinedName, ref.location,
            "no pulley named `" + ref.name + "`" + didYouMean(ref.name, namesOfKind("pulley")));
        ok = false;
        continue;
      }
      if (d->kind != "pulley") {
        diagnostics_.report(
            Code::WrongRouteElement, ref.location,
            "`" + ref.name + "` is " + withArticle(d->kind) + "; the route lists pulleys");
        diagnostics_.note(d->nameLocation, "defined here");
        ok = false;
        continue;
      }
      if (const auto [it, inserted] = seen.emplace(ref.name, ref.location); !inserted) {
        diagnostics_.report(Code::RouteRepeatsPulley, ref.location,
                            "pulley `" + ref.name +
                                "` appears twice in the route; the belt "
                                "passes each pulley once (the route closes on itself)");
        diagnostics_.note(it->second, "first listed here");
        ok = false;
        continue;
      }
      const int index = pulleyIndex(ref.name);
      if (index >= 0) {
        ir::Pulley& p = model_.pulleys[static_cast<std::size_t>(index)];
        p.routePosition = static_cast<int>(model_.route.size());
        p.routeLocation = ref.location;
        model_.route.push_back(index);
      }
    }
    if (ok && entries.size() < 2) {
      diagnostics_.report(Code::RouteTooShort, route.location,
                          "a route needs at least two pulleys");
    }
    for (const ir::Pulley& p : model_.pulleys) {
      if (p.routePosition >= 0 || !ok) continue;
      diagnostics_.report(Code::PulleyNotInRoute, p.location,
                          "pulley `" + p.name + "` is not in the route");
      diagnostics_.note(route.location, "the route");
    }
    // One driven body: the crank pulley, or the crank's hub (a rotor) whose
    // chain of couplings reaches the crank pulley (a crank damper).
    struct Driven {
      ir::Body body;
      std::string name;
      Location location;
      int excitation;
    };
    std::vector<Driven> driven;
    for (std::size_t i = 0; i < model_.pulleys.size(); ++i) {
      const ir::Pulley& p = model_.pulleys[i];
      if (p.prescribed)
        driven.push_back(
            {{ir::Body::Kind::Pulley, static_cast<int>(i)}, p.name, p.location, p.excitation});
    }
    for (std::size_t i = 0; i < model_.rotors.size(); ++i) {
      const ir::Rotor& r = model_.rotors[i];
      if (r.prescribed)
        driven.push_back(
            {{ir::Body::Kind::Rotor, static_cast<int>(i)}, r.name, r.location, r.excitation});
    }
    // In the order the file declares them.
    std::stable_sort(driven.begin(), driven.end(), [](const Driven& a, const Driven& b) {
      return std::pair(a.location.line, a.location.column) <
             std::pair(b.location.line, b.location.column);
    });
    if (driven.empty()) {
      diagnostics_.report(Code::PrescribedPulleyCount, route.location,
                          "no body is driven; give the crank pulley `driven by <excitation>` "
                          "(or `driven` for uniform rotation), or the crank's hub (a rotor) "
                          "that turns it");
    }
    for (std::size_t i = 1; i < driven.size(); ++i) {
      diagnostics_.report(Code::PrescribedPulleyCount, driven[i].location,
                          "only one body can be driven (the crank, or the crank's hub); `" +
                              driven[i].name + "` is a second one");
      diagnostics_.note(driven[0].location, "`" + driven[0].name + "` is driven");
    }
    if (driven.size() != 1) return;
    model_.driven = driven[0].body;
    model_.excitation = driven[0].excitation;
    // A hub no coupling joins to the belt was reported (E802).
    model_.crank = driven[0].body.kind == ir::Body::Kind::Pulley
                       ? driven[0].body.index
                       : model_.rotors[static_cast<std::size_t>(driven[0].body.index)].pulley;
    // The crank pulley, driven or turned by the crank's hub, on a fixed centre.
    const bool byHub = driven[0].body.kind == ir::Body::Kind::Rotor;
    if (model_.crank >= 0) {
      const ir::Pulley& crank = model_.pulleys[static_cast<std::size_t>(model_.crank)];
      if (crank.tensioner >= 0) {
        diagnostics_.report(Code::ConflictingProperties, crank.location,
                            "pulley `" + crank.name + "` is the crank pulley (" +
                                (byHub ? "the crank's hub `" + driven[0].name + "` turns it"
                                       : std::string("driven")) +
                                "); it cannot turn on a tensioner");
        if (byHub) diagnostics_.note(driven[0].location, "the crank's hub");
      }
    }
  }

  // A series over time belongs to one engine speed.
  void checkSeriesSpeeds() {
    if (model_.crank < 0) return;
    const int e = model_.excitation;
    if (e < 0) return;
    const ir::Excitation& ex = model_.excitations[static_cast<std::size_t>(e)];
    if (ex.kind != ir::Excitation::Kind::TimeSeries || ex.series.crankAngle.empty() ||
        ex.series.abscissa != ir::TimeSeries::Abscissa::Time)
      return;
    for (std::size_t i = 0; i < model_.analyses.size(); ++i) {
      if (model_.analyses[i].uniformCrank) continue;  // no excitation there
      for (const double speed : model_.analyses[i].speeds) {
        if (std::abs(speed / ex.series.measuredSpeed - 1) <= 0.01) continue;
        diagnostics_.report(
            Code::SeriesSpeedMismatch, model_.analyses[i].speedLocation,
            "analysis `" + model_.analyses[i].name + "` runs at " + rpm(speed) +
                " rpm, but the time series of excitation `" + ex.name +
                "` holds one engine cycle at " + rpm(ex.series.measuredSpeed) +
                " rpm; give the series over `crank_angle` to use it at other speeds");
        diagnostics_.note(ex.series.location, "the time series");
        break;
      }
    }
  }

  static std::string rpm(double w) { return rt::formatRpm(w); }

  // An analysis speed beyond the range of a table over engine speed (an
  // order's amplitude or phase, a load) uses the value at the table's end:
  // say so, once per analysis and table.
  void checkSpeedsInTables() {
    const auto loads = [&](const std::string& what, const ir::LoadTorque& l) {
      if (l.kind != ir::LoadTorque::Kind::OverEngineSpeed &&
          l.kind != ir::LoadTorque::Kind::PowerOverEngineSpeed)
        return;
      for (const ir::Analysis& a : model_.analyses)
        speedsOutside(a, l.table, "the load table of " + what, l.location);
    };
    for (const ir::Pulley& p : model_.pulleys) loads("pulley `" + p.name + "`", p.load);
    for (const ir::Rotor& r : model_.rotors) loads("rotor `" + r.name + "`", r.load);
    if (model_.crank < 0) return;
    const int e = model_.excitation;
    if (e < 0) return;
    const ir::Excitation& ex = model_.excitations[static_cast<std::size_t>(e)];
    for (const ir::Analysis& a : model_.analyses) {
      if (a.uniformCrank) continue;  // no excitation there
      for (const ir::Harmonic& h : ex.harmonics)
        for (const auto* v : {&h.amplitude, &h.phase})
          if (v->isTable)
            speedsOutside(
                a, v->table,
                "the table of order " + rt::roundTrip(h.order) + " of excitation `" + ex.name + "`",
                h.location);
    }
  }

  void speedsOutside(const ir::Analysis& a, const ir::Table& t, const std::string& what,
                     const Location& table) {
    const double lo = t.keys.front(), hi = t.keys.back();
    for (const double speed : a.speeds) {
      if (speed >= lo * (1 - 1e-12) && speed <= hi * (1 + 1e-12)) continue;
      diagnostics_.report(Code::SpeedOutsideTable, a.speedLocation,
                          "analysis `" + a.name + "` runs at " + rpm(speed) + " rpm, outside " +
                              what + " (" + rpm(lo) + " to " + rpm(hi) +
                              " rpm); the value at the nearest end is used");
      diagnostics_.note(table, "the table");
      return;
    }
  }

  // At each analysis speed: the crank keeps turning forwards under its
  // excitation (E407), the recording holds more than one output sample
  // (E405), and the samples resolve the highest engine order (W406): the
  // summary's minima, maxima and means come from them.
  void checkExcitationAtSpeeds() {
    if (model_.crank < 0) return;
    const int e = model_.excitation;
    const ir::Excitation* ex = e >= 0 ? &model_.excitations[static_cast<std::size_t>(e)] : nullptr;
    const double cycleAngle = ex && ex->strokes == 2 ? 2 * kPi : 4 * kPi;
    for (std::size_t i = 0; i < model_.analyses.size(); ++i) {
      const bool excited = ex && !model_.analyses[i].uniformCrank;
      if (excited) checkCrankTurnsForwards(*ex, i, cycleAngle);
      if (!checkRecordingHoldsSamples(model_.analyses[i], cycleAngle) && excited)
        checkOutputResolvesOrders(*ex, model_.analyses[i]);
    }
  }

  void checkCrankTurnsForwards(const ir::Excitation& ex, std::size_t analysis, double cycleAngle) {
    for (const double speed : model_.analyses[analysis].speeds) {
      const double lowest = lowestCrankSpeed(ex, speed, cycleAngle);
      if (lowest > 0) continue;
      diagnostics_.report(Code::CrankTurnsBack, model_.analyses[analysis].speedLocation,
                          "at " + rpm(speed) + " rpm the excitation `" + ex.name +
                              "` makes the crank turn backwards (its speed falls to " +
                              rpm(lowest) + " rpm); its amplitudes are too large");
      diagnostics_.note(ex.location, "the excitation");
      return;
    }
  }

  // True (and E405) when at some speed the recording is shorter than one
  // output interval.
  bool checkRecordingHoldsSamples(const ir::Analysis& a, double cycleAngle) {
    for (const double speed : a.speeds) {
      const double record = seconds(a.record, cycleAngle / speed);
      if (a.outputInterval <= record) continue;
      diagnostics_.report(Code::OutputLongerThanRecord, a.location,
                          "analysis `" + a.name + "` records " + rt::formatShort(record) +
                              " s at " + rpm(speed) + " rpm but outputs every " +
                              rt::formatShort(a.outputInterval) +
                              " s: its summary would come from one sample");
      return true;
    }
    return false;
  }

  // W406 at the speed and order with the fewest samples per period.
  void checkOutputResolvesOrders(const ir::Excitation& ex, const ir::Analysis& a) {
    double fewest = std::numeric_limits<double>::infinity(), speedAt = 0, orderAt = 0;
    for (const double speed : a.speeds)
      for (const ir::Harmonic& h : ex.harmonics) {
        const double samples = 2 * kPi / (h.order * speed) / a.outputInterval;
        if (samples < fewest) fewest = samples, speedAt = speed, orderAt = h.order;
      }
    if (fewest >= kSamplesPerPeriod) return;
    diagnostics_.report(Code::OutputTooCoarse, a.location,
                        "analysis `" + a.name + "` outputs every " +
                            rt::formatShort(a.outputInterval) + " s, " + rt::formatShort(fewest) +
                            " samples per period of order " + rt::roundTrip(orderAt) + " at " +
                            rpm(speedAt) +
                            " rpm; the summary's minima, maxima and means come from the samples "
                            "(at least " +
                            std::to_string(kSamplesPerPeriod) +
                            " per period keep a peak within 5 % of the amplitude)");
  }

  // 10 samples per period: a sampled sine's extreme is within 1 - cos(pi/10)
  // = 4.9 % of its amplitude.
  static constexpr int kSamplesPerPeriod = 10;

  // The lowest crank speed over an engine cycle at mean speed `speed` (rad/s),
  // or a positive lower bound of it: the orders' rate sampled 128 times per
  // period of the highest order (at most 2^18 samples), or a time series'
  // slope at its knots and between them.
  static double lowestCrankSpeed(const ir::Excitation& ex, double speed, double cycleAngle) {
    double lowest = speed;
    if (ex.kind == ir::Excitation::Kind::Orders) {
      const std::vector<rt::HarmonicCoefficients> harmonics = runtimeHarmonics(ex, speed);
      // The rate is at most speed * sum k A_k: below 1 the crank cannot turn back
      // (the usual case, and no sampling needed).
      double bound = 0;
      int highest = 1;
      for (const rt::HarmonicCoefficients& h : harmonics) {
        bound += 0.5 * h.halfOrders * h.amplitude;
        highest = std::max(highest, h.halfOrders);
      }
      if (bound < 1) return speed * (1 - bound);
      const int samples =
          std::min(32 * highest * static_cast<int>(std::lround(cycleAngle / kPi)), 1 << 18);
      for (int k = 0; k < samples; ++k)
        lowest = std::min(
            lowest,
            speed + rt::orderExcitation(harmonics, speed, cycleAngle / speed * k / samples).rate);
      return lowest;
    }
    const std::vector<double>& knots = ex.series.crankAngle;
    if (knots.size() < 3) return lowest;  // a spline needs three (the reader asks for four)
    const rt::PeriodicSpline spline(knots, ex.series.deviation, cycleAngle);
    for (std::size_t k = 0; k < knots.size(); ++k) {
      const double next = k + 1 < knots.size() ? knots[k + 1] : knots.front() + cycleAngle;
      for (const double x : {knots[k], 0.5 * (knots[k] + next)})
        lowest = std::min(lowest, speed * (1 + spline.evaluate(x).slope));
    }
    return lowest;
  }

  const ast::Drive& drive_;
  Diagnostics& diagnostics_;
  ir::Model model_;
  CheckContext context_;
  std::map<std::string, const ast::Declaration*> names_;
};

}  // namespace

std::optional<ir::Model> checkDrive(const ast::Drive& drive, SourceManager& sources,
                                    Diagnostics& diagnostics, const CheckOptions& options) {
  Checker checker(drive, sources, diagnostics, options);
  return checker.run();
}

}  // namespace beltc

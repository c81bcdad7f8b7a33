#include "compiler/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/output.hpp"
#include "compiler/property_reader.hpp"
#include "beltc/runtime/suggest.hpp"
#include "compiler/results.hpp"
#include "compiler/timeseries.hpp"

namespace beltc {
using rt::didYouMean;
namespace {

constexpr double kPi = std::numbers::pi;

// The values of a drive's quantities that can be meant, wide enough for any
// accessory drive on a test rig or in a car (and for the models of the
// tests: a 1e-7 kg*m^2 pulley, a 1e9 N*m friction that locks an arm), narrow
// enough that a unit given wrong by 1e6 or a value like 4.9e-324 is caught.
namespace physical {
const Bound beltStiffness =
    Bound::Positive.within(100, 1e8, "kN", 1e-3, "a belt's longitudinal stiffness EA");
const Bound beltDamping =
    Bound::NonNegative.within(0, 1e6, "N*s", 1, "a belt's damping per unit strain rate DA");
const Bound beltMass = Bound::NonNegative.within(0, 10, "kg/m", 1, "a belt's mass per length");
const Bound tension = Bound::Positive.within(1, 1e5, "N", 1, "an installation tension");
const Bound radius = Bound::Positive.within(1e-3, 1, "mm", 1e3, "a pulley's radius");
const Bound inertia =
    Bound::Positive.within(1e-7, 1e3, "kg*m^2", 1, "the inertia of a pulley or an arm");
const Bound torque = Bound::Any.within(-1e4, 1e4, "N*m", 1, "a load torque");
const Bound armLength = Bound::Positive.within(1e-3, 1, "mm", 1e3, "a tensioner arm's length");
const Bound pulleyMass = Bound::NonNegative.within(0, 100, "kg", 1, "a pulley's mass");
const Bound springRate =
    Bound::NonNegative.within(0, 1e6, "N*m/rad", 1, "a tensioner spring's rate");
const Bound springTorque = Bound::Any.within(-1e4, 1e4, "N*m", 1, "a tensioner spring's torque");
const Bound strutLength = Bound::Positive.within(1e-3, 1, "mm", 1e3, "a strut attachment's lever");
const Bound strutForce = Bound::Any.within(-1e6, 1e6, "N", 1, "a strut's preload");
const Bound strutRate = Bound::NonNegative.within(0, 1e10, "N/mm", 1e-3, "a strut spring's rate");
const Bound oilStiffness = Bound::Positive.within(1, 1e10, "N/mm", 1e-3, "an oil stiffness");
const Bound oilDamping = Bound::Positive.within(1e-3, 1e9, "N*s/mm", 1e-3, "an oil damping");
const Bound stopStiffness =
    Bound::Positive.within(1, 1e9, "N*m/rad", 1, "an end stop's stiffness");
const Bound stopDamping = Bound::NonNegative.within(0, 1e9, "N*m*s/rad^2", 1,
                                                    "an end stop's damping");
// The result files name amplitudes to 0.001 mm and frequencies to 0.001 Hz.
const Bound rigAmplitude = Bound::Positive.within(1e-6, 0.1, "mm", 1e3, "a rig's amplitude");
const Bound rigFrequency = Bound::Positive.within(0.01, 1e4, "Hz", 1, "a rig's frequency");
const Bound outputInterval =
    Bound::Positive.within(1e-7, 10, "s", 1, "an output interval");
const Bound absoluteTolerance =
    Bound::Positive.within(1e-15, 1, "", 1, "an absolute tolerance");
}  // namespace physical

const std::vector<std::string> kDeclarationKinds = {"belt",       "pulley",   "tensioner",
                                                    "excitation", "analysis", "rig"};

std::vector<const ast::Property*> propertiesOf(const ast::Declaration& d) {
  std::vector<const ast::Property*> properties;
  for (const ast::Member& m : d.members)
    if (const auto* p = std::get_if<ast::Property>(&m.kind)) properties.push_back(p);
  return properties;
}

std::vector<const ast::Block*> blocksOf(const ast::Declaration& d) {
  std::vector<const ast::Block*> blocks;
  for (const ast::Member& m : d.members)
    if (const auto* b = std::get_if<ast::Block>(&m.kind)) blocks.push_back(b);
  return blocks;
}

std::vector<const ast::Property*> propertiesOf(const ast::Block& b) {
  std::vector<const ast::Property*> properties;
  for (const ast::Property& p : b.properties) properties.push_back(&p);
  return properties;
}

std::string describeDeclaration(const ast::Declaration& d) {
  return d.kind + " `" + d.name + "`";
}

// "a pulley", "an excitation"
std::string withArticle(const std::string& kind) {
  const bool vowel = !kind.empty() && std::string("aeiou").find(kind[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + kind;
}

class Checker {
 public:
  Checker(const ast::Drive& drive, SourceManager& sources, Diagnostics& diagnostics,
          const CheckOptions& options)
      : drive_(drive), sources_(sources), diagnostics_(diagnostics), options_(options) {}

  std::optional<ir::Model> run() {
    model_.name = drive_.name;
    collectNames();
    // A file of rigs and tensioners only tests tensioners on their own.
    const auto declares = [&](const char* kind) {
      return std::any_of(drive_.declarations.begin(), drive_.declarations.end(),
                         [&](const ast::Declaration& d) { return d.kind == kind; });
    };
    model_.rigOnly = declares("rig") && !declares("pulley") && drive_.routes.empty();
    for (const ast::Declaration& d : drive_.declarations) {
      if (!isKnownKind(d.kind)) continue;
      if (d.kind == "belt") checkBelt(d);
      if (d.kind == "pulley") checkPulley(d);
      if (d.kind == "tensioner") checkTensioner(d);
      if (d.kind == "excitation") checkExcitation(d);
      if (d.kind == "analysis") checkAnalysis(d);
      if (d.kind == "rig") checkRig(d);
    }
    resolveRigs();
    if (model_.rigOnly) {
      for (const ir::Analysis& a : model_.analyses)
        diagnostics_.report(Code::WrongValueKind, a.location,
                            "analysis `" + a.name +
                                "` needs a belt drive (a belt, pulleys and a "
                                "route); this file only has rigs");
      if (diagnostics_.hasErrors()) return std::nullopt;
      return std::move(model_);
    }
    if (!beltSeen_) {
      diagnostics_.report(
          Code::MissingProperty, drive_.nameLocation,
          "drive `" + drive_.name +
              "` has no belt; declare one, e.g. "
              "`belt PK6 { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }`");
    }
    resolveExcitations();
    resolveArms();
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
  bool isKnownKind(const std::string& kind) const {
    return std::find(kDeclarationKinds.begin(), kDeclarationKinds.end(), kind) !=
           kDeclarationKinds.end();
  }

  void collectNames() {
    for (const ast::Declaration& d : drive_.declarations) {
      if (!isKnownKind(d.kind)) {
        diagnostics_.report(Code::UnknownDeclaration, d.kindLocation,
                            "unknown kind of declaration `" + d.kind + "`" +
                                didYouMean(d.kind, kDeclarationKinds) +
                                " (known: belt, pulley, tensioner, excitation, analysis, rig)");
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

  void noBlocks(const ast::Declaration& d) {
    for (const ast::Block* b : blocksOf(d)) {
      diagnostics_.report(Code::UnknownProperty, b->kindLocation,
                          describeDeclaration(d) + " has no block `" + b->kind + "`");
    }
  }

  // ---------------------------------------------------------------- belt
  void checkBelt(const ast::Declaration& d) {
    if (beltSeen_) {
      diagnostics_.report(Code::SecondDeclaration, d.nameLocation,
                          "a drive has one belt; `" + d.name + "` is a second one");
      diagnostics_.note(model_.belt.location, "the first belt is declared here");
      return;
    }
    beltSeen_ = true;
    PropertyReader r(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics_,
                     {"EA", "DA", "mass", "tension"});
    ir::Belt& belt = model_.belt;
    belt.name = d.name;
    belt.location = d.nameLocation;
    belt.stiffness =
        r.requiredQuantity("EA", dim::force(), physical::beltStiffness, "EA = 120 kN").value_or(0);
    belt.damping =
        r.requiredQuantity("DA", dim::forceTime(), physical::beltDamping, "DA = 15 N*s").value_or(0);
    belt.massPerLength =
        r.requiredQuantity("mass", dim::massPerLength(), physical::beltMass, "mass = 0.1 kg/m")
            .value_or(0);
    belt.tension =
        r.requiredQuantity("tension", dim::force(), physical::tension, "tension = 300 N").value_or(0);
    noBlocks(d);
    r.finish();
  }

  // -------------------------------------------------------------- pulley
  void checkPulley(const ast::Declaration& d) {
    if (!isFirstDefinition(d)) return;
    PropertyReader r(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics_,
                     {"center", "on", "radius", "side", "inertia", "load", "driven by"});
    ir::Pulley p;
    p.name = d.name;
    p.location = d.nameLocation;
    if (const auto arm = r.name("on")) {
      arms_.push_back({model_.pulleys.size(), arm->name, arm->location});
      if (const ast::Property* c = r.find("center")) {
        diagnostics_.report(Code::ConflictingProperties, c->keyLocation,
                            "pulley `" + d.name + "` turns on tensioner `" + arm->name +
                                "`, whose arm places its centre; `center` cannot be given too");
      }
    } else {
      if (!r.has("center")) r.missing("center", "center = (0, 0) mm");
      if (const auto c = r.vector("center", dim::length())) p.center = *c;
    }
    p.radius =
        r.requiredQuantity("radius", dim::length(), physical::radius, "radius = 40 mm").value_or(1);
    if (const auto side = r.keyword("side", {"inner", "back"}))
      p.side = *side == 0 ? ir::Side::Inner : ir::Side::Back;
    const ast::Property* driven = r.find("driven by");
    p.prescribed = driven != nullptr;
    if (driven) {
      if (driven->value)
        drivenBy_.push_back({model_.pulleys.size(),
                             std::get<ast::NameValue>(driven->value->kind).name,
                             driven->value->location});
      for (const char* key : {"inertia", "load"}) {
        if (const ast::Property* extra = r.find(key)) {
          diagnostics_.report(Code::ConflictingProperties, extra->keyLocation,
                              "pulley `" + d.name + "` is driven (its rotation is prescribed); `" +
                                  key + "` has no effect on it");
          diagnostics_.note(driven->keyLocation, "driven here");
        }
      }
    } else {
      if (!r.has("inertia")) {
        diagnostics_.report(Code::MissingProperty, d.closeLocation,
                            "pulley `" + d.name +
                                "` needs `inertia` (a free pulley, e.g. `inertia = 2e-4 kg*m^2`) "
                                "or `driven by` (the crank, whose rotation is prescribed)");
      }
      p.inertia = r.quantity("inertia", dim::inertia(), physical::inertia).value_or(1);
      if (const ast::Property* load = r.find("load")) p.load = loadTorque(r, *load);
    }
    noBlocks(d);
    r.finish();
    model_.pulleys.push_back(std::move(p));
  }

  ir::LoadTorque loadTorque(PropertyReader& r, const ast::Property& p) {
    ir::LoadTorque load;
    load.location = p.value ? p.value->location : p.keyLocation;
    if (p.value && std::holds_alternative<ast::TableValue>(p.value->kind)) {
      TableOver over{};
      if (auto t =
              r.table(p, {TableOver::Time, TableOver::Angle, TableOver::Speed}, dim::torque(),
                      physical::torque, over)) {
        load.kind = over == TableOver::Time    ? ir::LoadTorque::Kind::OverTime
                    : over == TableOver::Angle ? ir::LoadTorque::Kind::OverAngle
                                               : ir::LoadTorque::Kind::OverSpeed;
        load.table = std::move(*t);
      }
      return load;
    }
    if (const auto m = r.quantity("load", dim::torque(), physical::torque)) {
      load.kind = ir::LoadTorque::Kind::Constant;
      load.constant = *m;
    }
    return load;
  }

  // ----------------------------------------------------------- tensioner
  void checkTensioner(const ast::Declaration& d) {
    if (!isFirstDefinition(d)) return;
    PropertyReader r(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics_,
                     {"type",
                      "pivot",
                      "arm",
                      "angle",
                      "inertia",
                      "pulley_mass",
                      "spring_rate",
                      "spring_torque",
                      "preload_angle",
                      "friction",
                      "friction_loading",
                      "friction_unloading",
                      "stops",
                      "stop_stiffness",
                      "stop_damping",
                      "strut_attachment",
                      "strut_anchor",
                      "strut_preload",
                      "strut_rate",
                      "oil_stiffness",
                      "oil_damping"});
    ir::Tensioner t;
    t.name = d.name;
    t.location = d.nameLocation;
    if (const auto kind = r.keyword("type", {"mechanical", "hydraulic"}))
      t.kind = *kind == 0 ? ir::Tensioner::Kind::Mechanical : ir::Tensioner::Kind::Hydraulic;
    if (!r.has("pivot")) r.missing("pivot", "pivot = (-50, 200) mm");
    if (const auto pivot = r.vector("pivot", dim::length())) t.pivot = *pivot;
    t.armLength =
        r.requiredQuantity("arm", dim::length(), physical::armLength, "arm = 80 mm").value_or(1);
    t.nominalAngle =
        r.requiredQuantity("angle", dim::angle(), Bound::Any, "angle = -90 deg").value_or(0);
    t.armInertia =
        r.requiredQuantity("inertia", dim::inertia(), physical::inertia, "inertia = 1.5e-4 kg*m^2")
            .value_or(1);
    t.pulleyMass = r.quantity("pulley_mass", dim::mass(), physical::pulleyMass).value_or(0);
    checkStops(r, t);
    const bool mechanical = t.kind == ir::Tensioner::Kind::Mechanical;
    const std::vector<std::string> mechanicalKeys = {"spring_rate",      "spring_torque",
                                                     "preload_angle",    "friction",
                                                     "friction_loading", "friction_unloading"};
    const std::vector<std::string> hydraulicKeys = {"strut_attachment", "strut_anchor",
                                                    "strut_preload",    "strut_rate",
                                                    "oil_stiffness",    "oil_damping"};
    for (const std::string& key : mechanical ? hydraulicKeys : mechanicalKeys) {
      if (const ast::Property* p = r.find(key))
        diagnostics_.report(
            Code::ConflictingProperties, p->keyLocation,
            "`" + key + "` belongs to a " + (mechanical ? "hydraulic" : "mechanical") +
                " tensioner; `" + d.name + "` is " +
                (mechanical ? "mechanical (`type = hydraulic` makes it hydraulic)" : "hydraulic"));
    }
    if (mechanical)
      checkMechanical(r, t);
    else
      checkHydraulic(r, t);
    noBlocks(d);
    r.finish();
    model_.tensioners.push_back(std::move(t));
  }

  void checkMechanical(PropertyReader& r, ir::Tensioner& t) {
    t.springRate = r.requiredQuantity("spring_rate", dim::torque() / dim::angle(),
                                      physical::springRate, "spring_rate = 25 N*m/rad")
                       .value_or(0);
    const ast::Property* torque = r.find("spring_torque");
    const ast::Property* preload = r.find("preload_angle");
    if (torque && preload) {
      diagnostics_.report(Code::ConflictingProperties, preload->keyLocation,
                          "give the spring's `spring_torque` at the nominal angle or its "
                          "`preload_angle`, not both");
    } else if (torque) {
      t.springTorque = r.quantity("spring_torque", dim::torque(), physical::springTorque).value_or(0);
      t.springLocation = torque->keyLocation;
    } else if (preload) {
      t.springTorque =
          t.springRate * r.quantity("preload_angle", dim::angle(), Bound::Any).value_or(0);
      t.springLocation = preload->keyLocation;
    } else {
      r.missing("spring_torque", "spring_torque = 36 N*m");
    }
    const ast::Property* both = r.find("friction");
    const ast::Property* loading = r.find("friction_loading");
    const ast::Property* unloading = r.find("friction_unloading");
    if (both && (loading || unloading)) {
      diagnostics_.report(Code::ConflictingProperties, (loading ? loading : unloading)->keyLocation,
                          "give `friction` (the same both ways) or `friction_loading` and "
                          "`friction_unloading`, not both");
    } else if (both) {
      t.frictionLoading = t.frictionUnloading =
          r.quantity("friction", dim::torque(), Bound::NonNegative).value_or(0);
    } else if (loading || unloading) {
      if (!loading) r.missing("friction_loading", "friction_loading = 4 N*m");
      if (!unloading) r.missing("friction_unloading", "friction_unloading = 2 N*m");
      t.frictionLoading =
          r.quantity("friction_loading", dim::torque(), Bound::NonNegative).value_or(0);
      t.frictionUnloading =
          r.quantity("friction_unloading", dim::torque(), Bound::NonNegative).value_or(0);
    }
  }

  void checkHydraulic(PropertyReader& r, ir::Tensioner& t) {
    t.strutAttachment = r.requiredQuantity("strut_attachment", dim::length(), physical::strutLength,
                                           "strut_attachment = 60 mm")
                            .value_or(1);
    if (!r.has("strut_anchor")) r.missing("strut_anchor", "strut_anchor = (50, 160) mm");
    if (const auto anchor = r.vector("strut_anchor", dim::length())) t.strutAnchor = *anchor;
    t.strutPreload =
        r.requiredQuantity("strut_preload", dim::force(), physical::strutForce, "strut_preload = 400 N")
            .value_or(0);
    if (const ast::Property* p = r.find("strut_preload")) t.springLocation = p->keyLocation;
    t.strutRate = r.requiredQuantity("strut_rate", dim::force() / dim::length(), physical::strutRate,
                                     "strut_rate = 15 N/mm")
                      .value_or(0);
    t.oilStiffness = r.requiredQuantity("oil_stiffness", dim::force() / dim::length(),
                                        physical::oilStiffness, "oil_stiffness = 2000 N/mm")
                         .value_or(1);
    t.oilDamping = r.requiredQuantity("oil_damping", dim::forceTime() / dim::length(),
                                      physical::oilDamping, "oil_damping = 8 N*s/mm")
                       .value_or(1);
  }

  void checkStops(PropertyReader& r, ir::Tensioner& t) {
    const ast::Property* stops = r.find("stops");
    if (!stops) {
      for (const char* key : {"stop_stiffness", "stop_damping"})
        if (const ast::Property* p = r.find(key))
          diagnostics_.report(Code::ConflictingProperties, p->keyLocation,
                              "`" + std::string(key) + "` without `stops = [min, max] deg`");
      return;
    }
    const auto* list = stops->value ? std::get_if<ast::ListValue>(&stops->value->kind) : nullptr;
    if (!list || list->items.size() != 2) {
      r.wrongKind(*stops, "the two limits of the arm angle, e.g. `[-120, -60] deg`");
      return;
    }
    const auto low = toSI(list->items[0], dim::angle(), "`stops`", diagnostics_, &list->unit);
    const auto high = toSI(list->items[1], dim::angle(), "`stops`", diagnostics_, &list->unit);
    if (!low || !high) return;
    if (!(*low < *high)) {
      diagnostics_.report(Code::OutOfRange, stops->value->location,
                          "the first stop is the lower arm angle: it must be below the second");
      return;
    }
    t.hasStops = true;
    t.stopsLocation = stops->value->location;
    t.stopMin = *low;
    t.stopMax = *high;
    t.stopStiffness =
        r.quantity("stop_stiffness", dim::torque() / dim::angle(), physical::stopStiffness).value_or(1e4);
    // Hunt-Crossley damping: torque per rad of penetration per rad/s. The
    // default damps an impact at 1 deg penetration like 5 N*m*s/rad would.
    t.stopDamping =
        r.quantity("stop_damping", dim::torque() * dim::time() / dim::angle() / dim::angle(),
                   physical::stopDamping)
            .value_or(300);
    if (t.nominalAngle < t.stopMin || t.nominalAngle > t.stopMax) {
      diagnostics_.report(Code::OutOfRange, stops->value->location,
                          "the nominal arm angle lies outside the stops");
      if (const ast::Property* a = r.find("angle"))
        diagnostics_.note(a->keyLocation, "the nominal angle");
    }
  }

  // Whether `name`, referred to at `location`, names a tensioner (if not,
  // says so).
  bool isTensioner(const std::string& name, const Location& location) {
    const ast::Declaration* d = lookup(name);
    if (!d) {
      diagnostics_.report(
          Code::UndefinedName, location,
          "no tensioner named `" + name + "`" + didYouMean(name, namesOfKind("tensioner")));
      return false;
    }
    if (d->kind != "tensioner") {
      diagnostics_.report(Code::WrongValueKind, location,
                          "`" + name + "` is " + withArticle(d->kind) + ", not a tensioner");
      diagnostics_.note(d->nameLocation, "defined here");
      return false;
    }
    return true;
  }

  // Every pulley `on` a tensioner gets its centre from the arm; every
  // tensioner carries exactly one pulley.
  void resolveArms() {
    std::vector<int> pulleysOn(model_.tensioners.size(), 0);
    for (const ArmRef& ref : arms_) {
      if (!isTensioner(ref.tensioner, ref.location)) continue;
      int index = -1;
      for (std::size_t i = 0; i < model_.tensioners.size(); ++i)
        if (model_.tensioners[i].name == ref.tensioner) index = static_cast<int>(i);
      if (index < 0) continue;
      ir::Pulley& p = model_.pulleys[ref.pulley];
      ir::Tensioner& t = model_.tensioners[static_cast<std::size_t>(index)];
      if (p.prescribed) {
        diagnostics_.report(
            Code::ConflictingProperties, ref.location,
            "pulley `" + p.name + "` is driven; the crank cannot turn on a tensioner");
        continue;
      }
      if (++pulleysOn[static_cast<std::size_t>(index)] > 1) {
        diagnostics_.report(Code::SecondDeclaration, ref.location,
                            "tensioner `" + t.name + "` already carries pulley `" +
                                model_.pulleys[static_cast<std::size_t>(t.pulley)].name + "`");
        continue;
      }
      p.tensioner = index;
      t.pulley = static_cast<int>(ref.pulley);
      p.center = {t.pivot.x + t.armLength * std::cos(t.nominalAngle),
                  t.pivot.y + t.armLength * std::sin(t.nominalAngle)};
    }
    for (std::size_t i = 0; i < model_.tensioners.size(); ++i) {
      if (pulleysOn[i] > 0 || model_.rigOnly) continue;
      diagnostics_.report(
          Code::MissingProperty, model_.tensioners[i].location,
          "tensioner `" + model_.tensioners[i].name +
              "` carries no pulley; give one pulley `on = " + model_.tensioners[i].name + "`");
    }
  }

  // ------------------------------------------------------------------ rig
  void checkRig(const ast::Declaration& d) {
    if (!isFirstDefinition(d)) return;
    PropertyReader r(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics_,
                     {"tensioner", "direction", "amplitude", "frequency", "settle", "record",
                      "samples", "rtol", "atol"});
    ir::Rig rig;
    rig.name = d.name;
    rig.location = d.nameLocation;
    if (const auto t = r.name("tensioner"))
      rigTensioners_.push_back({model_.rigs.size(), t->name, t->location});
    else
      r.missing("tensioner", "tensioner = Tensioner");
    if (const auto direction = r.quantity("direction", dim::angle(), Bound::Any)) {
      rig.direction = *direction;
      rig.directionGiven = true;
    } else if (model_.rigOnly && !r.has("direction")) {
      r.missing("direction", "direction = 0 deg");
    }
    rig.amplitudes = positiveList(
        r, "amplitude", dim::length(), physical::rigAmplitude, "amplitude = [0.5, 1, 2] mm",
        [](double metres) { return rt::decimalLabel(1e3 * metres); }, "mm");
    rig.frequencies = positiveList(
        r, "frequency", dim::none() / dim::time(), physical::rigFrequency, "frequency = [2, 10] Hz",
        [](double hertz) { return rt::decimalLabel(hertz); }, "Hz");
    if (const auto settle = r.quantity("settle", dim::cycles(), Bound::NonNegative))
      rig.settlePeriods = *settle;
    if (const auto record = r.quantity("record", dim::cycles(), Bound::Positive))
      rig.recordPeriods = *record;
    if (const auto samples = r.quantity("samples", dim::none(), Bound::Positive)) {
      if (*samples < 8 || *samples > 1e5 || *samples != std::floor(*samples))
        diagnostics_.report(
            Code::OutOfRange, r.find("samples")->value->location,
            "`samples` (per period of the motion) is a whole number from 8 to 100000");
      else
        rig.samplesPerPeriod = static_cast<int>(*samples);
    }
    readTolerances(r, rig.relativeTolerance, rig.absoluteTolerance);
    const double rows = (rig.settlePeriods + rig.recordPeriods) * rig.samplesPerPeriod;
    if (rows > kMaxOutputSamples)
      diagnostics_.report(Code::LimitExceeded, d.nameLocation,
                          "rig `" + d.name + "` would sample more than " +
                              std::to_string(static_cast<long>(kMaxOutputSamples)) +
                              " times per test condition");
    noBlocks(d);
    r.finish();
    model_.rigs.push_back(std::move(rig));
  }

  // The integrator's tolerances of an analysis or a rig.
  void readTolerances(PropertyReader& r, double& relative, double& absolute) {
    if (const auto rtol = r.quantity("rtol", dim::none(), Bound::Positive)) {
      if (*rtol >= 0.1 || *rtol < 1e-14)
        diagnostics_.report(Code::OutOfRange, r.find("rtol")->value->location,
                            "`rtol` must lie between 1e-14 and 0.1");
      else
        relative = *rtol;
    }
    if (const auto atol = r.quantity("atol", dim::none(), physical::absoluteTolerance))
      absolute = *atol;
  }

  // Whether `v` names the same result file as one of `earlier` (`label`
  // gives the name's text, to 0.001 of `unit`); if so, says so at `item`.
  bool listedTwice(const std::vector<double>& earlier, std::set<std::string>& labels, double v,
                   std::string (*label)(double), const ast::Quantity& item, std::string_view what,
                   std::string_view unit) {
    if (labels.insert(label(v)).second) return false;
    const bool exactly = std::find(earlier.begin(), earlier.end(), v) != earlier.end();
    diagnostics_.report(Code::DuplicateProperty, item.location,
                        std::string(what) + " " + writtenAs(item) + " is listed twice" +
                            (exactly ? "" : " (to the 0.001 " + std::string(unit) +
                                                " of the result files' names)"));
    return true;
  }

  // A quantity or a list of them, each positive.
  // `label` names a value in the result files (to 0.001 of `unit`): two
  // values with the same label are one listed twice.
  std::vector<double> positiveList(PropertyReader& r, std::string_view key, const Dimension& d,
                                   const Bound& bound, std::string_view example,
                                   std::string (*label)(double), std::string_view unit) {
    std::vector<double> values;
    const ast::Property* p = r.find(key);
    if (!p) {
      r.missing(key, example);
      return values;
    }
    const std::string what = "`" + std::string(key) + "`";
    if (const auto* q = p->value ? std::get_if<ast::Quantity>(&p->value->kind) : nullptr) {
      if (auto v = toSI(*q, d, what, diagnostics_);
          v && checkBound(*v, bound, *q, what, diagnostics_))
        values.push_back(*v);
    } else if (const auto* list =
                   p->value ? std::get_if<ast::ListValue>(&p->value->kind) : nullptr) {
      std::set<std::string> labels;
      for (const ast::Quantity& item : list->items) {
        const auto v = toSI(item, d, what, diagnostics_, &list->unit);
        if (!v || !checkBound(*v, bound, item, what, diagnostics_)) continue;
        if (!listedTwice(values, labels, *v, label, item, key, unit)) values.push_back(*v);
      }
    } else {
      r.wrongKind(*p, describe(d) + " or a list of them");
    }
    return values;
  }

  void resolveRigs() {
    for (const RigRef& ref : rigTensioners_) {
      if (!isTensioner(ref.tensioner, ref.location)) continue;
      for (std::size_t i = 0; i < model_.tensioners.size(); ++i)
        if (model_.tensioners[i].name == ref.tensioner)
          model_.rigs[ref.rig].tensioner = static_cast<int>(i);
    }
  }

  // ---------------------------------------------------------- excitation
  void checkExcitation(const ast::Declaration& d) {
    if (!isFirstDefinition(d)) return;
    PropertyReader r(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics_,
                     {"strokes", "irregularity", "order"});
    ir::Excitation e;
    e.name = d.name;
    e.location = d.nameLocation;
    int strokes = 4;
    if (const auto s = r.quantity("strokes", dim::none(), Bound::Positive)) {
      if (*s != 2 && *s != 4) {
        diagnostics_.report(Code::OutOfRange, r.find("strokes")->value->location,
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
        diagnostics_.report(Code::UnknownProperty, b->kindLocation,
                            describeDeclaration(d) + " has no block `" + b->kind + "`" +
                                didYouMean(b->kind, {"order", "timeseries"}) +
                                " (use `order 2 { ... }` or `timeseries \"file.csv\" { ... }`)");
    }
    const ast::Property* irregularity = r.find("irregularity");
    const int forms = (!orderBlocks.empty()) + (!seriesBlocks.empty()) + (irregularity != nullptr);
    if (forms == 0) {
      diagnostics_.report(Code::MissingProperty, d.closeLocation,
                          describeDeclaration(d) +
                              " needs engine orders (`order 2 { amplitude = 1 deg }`), a time "
                              "series (`timeseries \"crank.csv\" { ... }`) or an `irregularity`");
    } else if (forms > 1) {
      diagnostics_.report(Code::ConflictingProperties, d.nameLocation,
                          describeDeclaration(d) +
                              " mixes engine orders, a time series and an irregularity; give one");
    }
    if (seriesBlocks.size() > 1) {
      diagnostics_.report(Code::SecondDeclaration, seriesBlocks[1]->kindLocation,
                          "an excitation has one time series");
    }

    if (irregularity) {
      if (const ast::Property* o = r.find("order"); !o) {
        r.missing("order", "order = 2");
      }
      checkIrregularity(r, *irregularity, e);
    } else if (const ast::Property* o = r.find("order")) {
      diagnostics_.report(Code::ConflictingProperties, o->keyLocation,
                          "`order = ...` goes with `irregularity`; for engine orders write blocks "
                          "such as `order 2 { amplitude = 1.4 deg  phase = 0 deg }`");
    }
    for (const ast::Block* b : orderBlocks) checkOrder(d, *b, e);
    // The excitation kernel takes the orders in increasing order.
    std::stable_sort(
        e.harmonics.begin(), e.harmonics.end(),
        [](const ir::Harmonic& a, const ir::Harmonic& b) { return a.order < b.order; });
    if (!seriesBlocks.empty()) {
      e.kind = ir::Excitation::Kind::TimeSeries;
      if (auto series = readTimeSeries(*seriesBlocks.front(), cycleAngle, options_.baseDirectory,
                                       sources_, diagnostics_))
        e.series = std::move(*series);
    }
    r.finish();
    model_.excitations.push_back(std::move(e));
  }

  // A number (or a table over speed) of the given dimension.
  std::optional<ir::SpeedDependent> speedDependent(PropertyReader& r, const ast::Property& p,
                                                   const Dimension& d, const Bound& bound) {
    ir::SpeedDependent v;
    if (p.value && std::holds_alternative<ast::TableValue>(p.value->kind)) {
      TableOver over{};
      auto t = r.table(p, {TableOver::Speed}, d, bound, over);
      if (!t) return std::nullopt;
      v.isTable = true;
      v.table = std::move(*t);
      return v;
    }
    const auto value = r.quantity(p.key, d, bound);
    if (!value) return std::nullopt;
    v.constant = *value;
    return v;
  }

  void checkOrder(const ast::Declaration& d, const ast::Block& b, ir::Excitation& e) {
    const auto* q = std::get_if<ast::Quantity>(&b.argument.kind);
    ir::Harmonic h;
    h.location = b.kindLocation;
    if (!q || !q->unit.empty() || !(q->number > 0)) {
      diagnostics_.report(
          Code::OutOfRange, b.argument.location,
          "an engine order is a positive plain number, e.g. `order 2` or `order 1.5`");
    } else {
      h.order = q->number;
      checkOrderValue(h.order, q->numberText, b.argument.location, e.strokes);
      for (const ir::Harmonic& other : e.harmonics) {
        if (other.order == h.order) {
          diagnostics_.report(
              Code::DuplicateProperty, b.argument.location,
              "order " + q->numberText + " is given twice in " + describeDeclaration(d));
          diagnostics_.note(other.location, "first given here");
        }
      }
    }
    PropertyReader r(
        "`order " + (q ? q->numberText : std::string("?")) + "` of " + describeDeclaration(d),
        propertiesOf(b), b.location, diagnostics_, {"amplitude", "phase"});
    if (const ast::Property* a = r.find("amplitude")) {
      if (auto v = speedDependent(r, *a, dim::angle(), Bound::NonNegative)) h.amplitude = *v;
    } else {
      r.missing("amplitude", "amplitude = 1.4 deg");
    }
    if (const ast::Property* p = r.find("phase")) {
      if (auto v = speedDependent(r, *p, dim::angle(), Bound::Any)) h.phase = *v;
    }
    r.finish();
    e.harmonics.push_back(std::move(h));
  }

  // An order is at most kMaxOrder and repeats over one engine cycle
  // (strokes / 2 crank revolutions): a multiple of 0.5 for a four-stroke
  // engine, whole for a two-stroke one; otherwise the recorded cycles would not
  // hold whole periods. False (and an error) if not.
  bool checkOrderValue(double order, const std::string& text, const Location& where,
                       int strokes) {
    if (order > kMaxOrder) {
      diagnostics_.report(Code::OutOfRange, where,
                          "engine orders go up to " + rt::formatWhole(kMaxOrder) + "; `" + text +
                              "` is not one");
      return false;
    }
    const double perCycle = order * strokes / 2;  // periods per engine cycle
    if (std::abs(perCycle - std::round(perCycle)) <= 1e-9) return true;
    diagnostics_.report(Code::OutOfRange, where,
                        strokes == 4 ? "engine orders of a four-stroke engine are multiples of 0.5 "
                                       "(one engine cycle is two crank revolutions); `" +
                                           text + "` is not"
                                     : "engine orders of a two-stroke engine are whole numbers "
                                       "(one engine cycle is one crank revolution); `" +
                                           text + "` is not");
    return false;
  }

  // A degree of cyclic irregularity delta = (w_max - w_min) / w_mean, with a
  // single order k: the angle amplitude is delta / (2 k) (physics.md §8).
  void checkIrregularity(PropertyReader& r, const ast::Property& p, ir::Excitation& e) {
    const auto order = r.quantity("order", dim::none(), Bound::Positive);
    auto delta = speedDependent(r, p, dim::none(), Bound::NonNegative);
    diagnostics_.report(Code::IrregularityOnly, p.keyLocation,
                        "a degree of cyclic irregularity implies a single engine order with phase "
                        "0; give `order N { amplitude = ...  phase = ... }` blocks if the Fourier "
                        "coefficients are known");
    if (!order) return;
    const ast::Property* o = r.find("order");
    if (!checkOrderValue(*order, rt::roundTrip(*order),
                         o->value ? o->value->location : o->keyLocation, e.strokes) ||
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

  // ------------------------------------------------------------ analysis
  void checkAnalysis(const ast::Declaration& d) {
    if (!isFirstDefinition(d)) return;
    PropertyReader r(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics_,
                     {"speed", "settle", "record", "output every", "integrator", "rtol", "atol"});
    ir::Analysis a;
    a.name = d.name;
    a.location = d.nameLocation;
    if (const ast::Property* s = r.find("speed")) {
      a.speeds = speeds(*s, r);
      const auto fastest = std::max_element(a.speeds.begin(), a.speeds.end());
      if (fastest != a.speeds.end() && *fastest > rt::kFastestEngine)
        diagnostics_.report(Code::SpeedBeyondAnyEngine, s->value->location,
                            "a crank speed of " + rt::formatRpm(*fastest) +
                                " rpm is beyond any engine (road engines reach about 9 000 rpm, "
                                "racing engines 20 000 rpm); is the unit right?");
      analysisSpeedLocations_.push_back(s->value ? s->value->location : s->keyLocation);
    } else {
      r.missing("speed", "speed = 800 rpm");
      analysisSpeedLocations_.push_back(d.closeLocation);
    }
    a.settle = duration(r, "settle", {20, true}, Bound::NonNegative);
    a.record = duration(r, "record", {2, true}, Bound::Positive);
    if (const auto dt = r.quantity("output every", dim::time(), physical::outputInterval))
      a.outputInterval = *dt;
    if (const auto k = r.keyword("integrator", {"dopri5", "bulirsch_stoer", "cvode"}))
      a.integrator = static_cast<ir::IntegratorKind>(*k);
    readTolerances(r, a.relativeTolerance, a.absoluteTolerance);
    checkLimits(d, a);
    noBlocks(d);
    r.finish();
    model_.analyses.push_back(std::move(a));
  }

  ir::Duration duration(PropertyReader& r, std::string_view key, ir::Duration fallback,
                        const Bound& bound) {
    int which = 0;
    const auto v = r.quantityOneOf(key, {dim::cycles(), dim::time()}, bound, which);
    if (!v) return fallback;
    return {*v, which == 0};
  }

  std::vector<double> speeds(const ast::Property& p, PropertyReader& r) {
    std::vector<double> result;
    const std::string what = "`speed`";
    const Dimension d = dim::angularSpeed();
    if (!p.value) return result;
    if (const auto* q = std::get_if<ast::Quantity>(&p.value->kind)) {
      if (auto v = toSI(*q, d, what, diagnostics_);
          v && checkBound(*v, Bound::Positive, *q, what, diagnostics_))
        result.push_back(*v);
    } else if (const auto* list = std::get_if<ast::ListValue>(&p.value->kind)) {
      std::set<std::string> labels;
      for (const ast::Quantity& item : list->items) {
        if (!item.unit.empty() && !list->unit.empty()) {
          diagnostics_.report(Code::DimensionMismatch, item.unit.location,
                              "give the unit either after each speed or once after `]`, not both");
          continue;
        }
        if (auto v = toSI(item, d, what, diagnostics_, &list->unit);
            v && checkBound(*v, Bound::Positive, item, what, diagnostics_)) {
          if (!listedTwice(result, labels, *v, rt::speedLabel, item, "speed", "rpm"))
            result.push_back(*v);
        }
      }
    } else if (const auto* range = std::get_if<ast::RangeValue>(&p.value->kind)) {
      const auto from = toSI(range->from, d, what, diagnostics_);
      const auto to = toSI(range->to, d, what, diagnostics_);
      if (!range->step) {
        diagnostics_.report(
            Code::MissingProperty, p.value->location,
            "a range of speeds needs a step, e.g. `630 rpm .. 1700 rpm step 50 rpm`");
        return result;
      }
      const auto step = toSI(*range->step, d, "the step of `speed`", diagnostics_);
      if (!from || !to || !step) return result;
      if (!checkBound(*from, Bound::Positive, range->from, what, diagnostics_)) return result;
      if (!checkBound(*step, Bound::Positive, *range->step, "the step of `speed`", diagnostics_))
        return result;
      if (*to < *from) {
        diagnostics_.report(Code::OutOfRange, range->to.location, "the range ends below its start");
        return result;
      }
      const double count = std::floor((*to - *from) / *step * (1 + 1e-12)) + 1;
      if (count > kMaxOperatingPoints) {
        diagnostics_.report(Code::LimitExceeded, p.value->location,
                            "this range gives " + operatingPoints(count) + "; at most " +
                                std::to_string(kMaxOperatingPoints) + " are allowed");
        return result;
      }
      for (long i = 0; i < static_cast<long>(count); ++i) {
        result.push_back(*from + static_cast<double>(i) * *step);
        if (i > 0 && rt::speedLabel(result[result.size() - 2]) == rt::speedLabel(result.back())) {
          diagnostics_.report(Code::OutOfRange, range->step->location,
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
      diagnostics_.report(Code::LimitExceeded, p.value->location,
                          "this list gives " + operatingPoints(static_cast<double>(result.size())) +
                              "; at most " + std::to_string(kMaxOperatingPoints) + " are allowed");
      result.clear();
    }
    return result;
  }

  // "12000 operating points" (a count too large to be exact in three digits).
  static std::string operatingPoints(double count) {
    return rt::formatWhole(count) + " operating points";
  }

  // Long runs and huge outputs are errors, not hours of computing.
  void checkLimits(const ast::Declaration& d, const ir::Analysis& a) {
    for (const double speed : a.speeds) {
      const double cycleTime = 4 * kPi / speed;  // four-stroke; the stricter case
      const double settle = a.settle.inCycles ? a.settle.value : a.settle.value / cycleTime;
      const double record = a.record.inCycles ? a.record.value : a.record.value / cycleTime;
      const double recordTime = seconds(a.record, cycleTime);
      if (settle + record > kMaxCyclesPerOperatingPoint) {
        diagnostics_.report(Code::LimitExceeded, d.nameLocation,
                            "analysis `" + d.name + "` simulates more than " +
                                std::to_string(static_cast<long>(kMaxCyclesPerOperatingPoint)) +
                                " engine cycles per operating point");
        return;
      }
      if (recordTime / a.outputInterval > kMaxOutputSamples) {
        diagnostics_.report(
            Code::LimitExceeded, d.nameLocation,
            "analysis `" + d.name + "` would write more than " +
                std::to_string(static_cast<long>(kMaxOutputSamples)) +
                " output rows per operating point; record less or output less often");
        return;
      }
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

  int excitationIndex(const std::string& name) const {
    for (std::size_t i = 0; i < model_.excitations.size(); ++i)
      if (model_.excitations[i].name == name) return static_cast<int>(i);
    return -1;
  }

  int pulleyIndex(const std::string& name) const {
    for (std::size_t i = 0; i < model_.pulleys.size(); ++i)
      if (model_.pulleys[i].name == name) return static_cast<int>(i);
    return -1;
  }

  void resolveExcitations() {
    std::vector<bool> used(model_.excitations.size(), false);
    for (const DrivenBy& ref : drivenBy_) {
      const ast::Declaration* d = lookup(ref.excitation);
      if (!d) {
        diagnostics_.report(Code::UndefinedName, ref.location,
                            "no excitation named `" + ref.excitation + "`" +
                                didYouMean(ref.excitation, namesOfKind("excitation")));
        continue;
      }
      if (d->kind != "excitation") {
        diagnostics_.report(
            Code::WrongValueKind, ref.location,
            "`" + ref.excitation + "` is " + withArticle(d->kind) + ", not an excitation");
        diagnostics_.note(d->nameLocation, "defined here");
        continue;
      }
      const int index = excitationIndex(ref.excitation);
      if (index < 0) continue;
      model_.pulleys[ref.pulley].excitation = index;
      used[static_cast<std::size_t>(index)] = true;
    }
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (used[i]) continue;
      diagnostics_.report(Code::UnusedElement, model_.excitations[i].location,
                          "excitation `" + model_.excitations[i].name +
                              "` is not used: no pulley is `driven by` it");
    }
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
    std::vector<const ir::Pulley*> driven;
    for (const ir::Pulley& p : model_.pulleys)
      if (p.prescribed) driven.push_back(&p);
    if (driven.empty()) {
      diagnostics_.report(Code::PrescribedPulleyCount, route.location,
                          "no pulley is driven; give the crank pulley `driven by <excitation>` "
                          "(or `driven` for uniform rotation)");
    }
    for (std::size_t i = 1; i < driven.size(); ++i) {
      diagnostics_.report(
          Code::PrescribedPulleyCount, driven[i]->location,
          "only one pulley can be driven; `" + driven[i]->name + "` is a second one");
      diagnostics_.note(driven[0]->location, "`" + driven[0]->name + "` is driven");
    }
    if (driven.size() == 1) model_.crank = pulleyIndex(driven[0]->name);
  }

  // A series over time belongs to one engine speed.
  void checkSeriesSpeeds() {
    if (model_.crank < 0) return;
    const int e = model_.pulleys[static_cast<std::size_t>(model_.crank)].excitation;
    if (e < 0) return;
    const ir::Excitation& ex = model_.excitations[static_cast<std::size_t>(e)];
    if (ex.kind != ir::Excitation::Kind::TimeSeries || ex.series.crankAngle.empty() ||
        ex.series.abscissa != ir::TimeSeries::Abscissa::Time)
      return;
    for (std::size_t i = 0; i < model_.analyses.size(); ++i) {
      for (const double speed : model_.analyses[i].speeds) {
        if (std::abs(speed / ex.series.measuredSpeed - 1) <= 0.01) continue;
        diagnostics_.report(
            Code::SeriesSpeedMismatch, analysisSpeedLocations_[i],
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

  // An analysis speed beyond the range of an amplitude or phase table uses the
  // value at the table's end: say so.
  void checkSpeedsInTables() {
    if (model_.crank < 0) return;
    const int e = model_.pulleys[static_cast<std::size_t>(model_.crank)].excitation;
    if (e < 0) return;
    const ir::Excitation& ex = model_.excitations[static_cast<std::size_t>(e)];
    for (std::size_t i = 0; i < model_.analyses.size(); ++i) {
      for (const ir::Harmonic& h : ex.harmonics) {
        for (const auto* v : {&h.amplitude, &h.phase}) {
          if (!v->isTable) continue;
          const double lo = v->table.keys.front(), hi = v->table.keys.back();
          for (const double speed : model_.analyses[i].speeds) {
            if (speed >= lo * (1 - 1e-12) && speed <= hi * (1 + 1e-12)) continue;
            diagnostics_.report(Code::SpeedOutsideTable, analysisSpeedLocations_[i],
                                "analysis `" + model_.analyses[i].name + "` runs at " + rpm(speed) +
                                    " rpm, outside the table of order " + rt::roundTrip(h.order) +
                                    " of excitation `" + ex.name + "` (" + rpm(lo) + " to " +
                                    rpm(hi) + " rpm); the value at the nearest end is used");
            diagnostics_.note(h.location, "the table");
            break;
          }
        }
      }
    }
  }

  // At each analysis speed: the crank keeps turning forwards under its
  // excitation (E407), the recording holds more than one output sample
  // (E405), and the samples resolve the highest engine order (W406): the
  // summary's minima, maxima and means come from them.
  void checkExcitationAtSpeeds() {
    if (model_.crank < 0) return;
    const int e = model_.pulleys[static_cast<std::size_t>(model_.crank)].excitation;
    const ir::Excitation* ex = e >= 0 ? &model_.excitations[static_cast<std::size_t>(e)] : nullptr;
    const double cycleAngle = ex && ex->strokes == 2 ? 2 * kPi : 4 * kPi;
    for (std::size_t i = 0; i < model_.analyses.size(); ++i) {
      if (ex) checkCrankTurnsForwards(*ex, i, cycleAngle);
      if (!checkRecordingHoldsSamples(model_.analyses[i], cycleAngle) && ex)
        checkOutputResolvesOrders(*ex, model_.analyses[i]);
    }
  }

  void checkCrankTurnsForwards(const ir::Excitation& ex, std::size_t analysis, double cycleAngle) {
    for (const double speed : model_.analyses[analysis].speeds) {
      const double lowest = lowestCrankSpeed(ex, speed, cycleAngle);
      if (lowest > 0) continue;
      diagnostics_.report(Code::CrankTurnsBack, analysisSpeedLocations_[analysis],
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
                            "(at least " + std::to_string(kSamplesPerPeriod) +
                            " per period keep a peak within 5 % of the amplitude)");
  }

  // Orders beyond the hundreds are no engine's; the excitation kernel counts
  // half orders in an int.
  static constexpr double kMaxOrder = 1000;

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
        lowest = std::min(lowest, speed + rt::orderExcitation(harmonics, speed,
                                                              cycleAngle / speed * k / samples)
                                              .rate);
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

  struct RigRef {
    std::size_t rig;
    std::string tensioner;
    Location location;
  };

  struct ArmRef {
    std::size_t pulley;
    std::string tensioner;
    Location location;
  };

  struct DrivenBy {
    std::size_t pulley;
    std::string excitation;
    Location location;
  };

  const ast::Drive& drive_;
  SourceManager& sources_;
  Diagnostics& diagnostics_;
  const CheckOptions& options_;
  ir::Model model_;
  std::map<std::string, const ast::Declaration*> names_;
  std::vector<DrivenBy> drivenBy_;
  std::vector<ArmRef> arms_;
  std::vector<RigRef> rigTensioners_;
  std::vector<Location> analysisSpeedLocations_;
  bool beltSeen_ = false;
};

}  // namespace

std::optional<ir::Model> checkDrive(const ast::Drive& drive, SourceManager& sources,
                                    Diagnostics& diagnostics, const CheckOptions& options) {
  Checker checker(drive, sources, diagnostics, options);
  return checker.run();
}

}  // namespace beltc

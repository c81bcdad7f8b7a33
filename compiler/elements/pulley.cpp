// A pulley: fixed, on a tensioner's arm (`on`), or the crank (`driven by`);
// a free one has an inertia and a load (physics.md §1).
#include <cmath>

#include "beltc/runtime/format.hpp"
#include "compiler/elements/element.hpp"

namespace beltc::elements::pulley {

const ElementSchema& schema() {
  static const ElementSchema s{
      "pulley",
      {
          {.key = "center",
           .shape = ValueShape::Point,
           .unit = "mm",
           .fallback = "required, unless `on`",
           .example = "center = (0, 0) mm",
           .meaning = "centre of the pulley"},
          {.key = "on",
           .shape = ValueShape::Name,
           .fallback = "—",
           .meaning = "the tensioner whose arm carries the pulley (its centre then moves with "
                      "the arm)"},
          {.key = "radius",
           .unit = "mm",
           .sign = Bound::Sign::Positive,
           .least = 1e-3,
           .most = 1,
           .range = "a pulley's radius",
           .fallback = "required, unless `diameter` or `effective_diameter`",
           .example = "radius = 40 mm",
           .meaning = "pitch radius"},
          {.key = "diameter",
           .unit = "mm",
           .sign = Bound::Sign::Positive,
           .least = 2e-3,
           .most = 2,
           .range = "a pulley's diameter",
           .fallback = "—",
           .meaning = "pitch diameter, instead of `radius`"},
          {.key = "effective_diameter",
           .unit = "mm",
           .sign = Bound::Sign::Positive,
           .least = 2e-3,
           .most = 2,
           .range = "a pulley's diameter",
           .fallback = "—",
           .meaning = "the diameter of the belt's effective line on the pulley (an inner "
                      "pulley's effective diameter, as catalogues give it), instead of `radius`: "
                      "the pitch diameter is d_e + 2h on an inner pulley and d_e − 2h on a "
                      "back-side one, h the belt's `pitch_offset`"},
          {.key = "side",
           .shape = ValueShape::Keyword,
           .fallback = "`inner`",
           .meaning = "`inner`: inside the belt loop, on the ribbed side; `back`: the belt's "
                      "back runs on it",
           .keywords = {"inner", "back"}},
          {.key = "slip",
           .shape = ValueShape::Keyword,
           .fallback = "the belt's `slip`",
           .meaning = "`capstan`: the belt slips on this pulley where its tension ratio reaches "
                      "the capstan limit e^{μβ} (physics.md §6); `creep`: that, and below it "
                      "the belt creeps by the strain of its arriving span (docs/model.md); "
                      "`none`: it holds",
           .keywords = {"none", "capstan", "creep"}},
          frictionCoefficientProperty(
              {.key = "friction",
               .fallback = "the belt's `friction` (`back_friction` on a back-side pulley)",
               .example = "friction = 0.6",
               .meaning = "the friction coefficient μ between the belt and this pulley, for its "
                          "slip margin and its slip"}),
          drivenProperty("the crank"),
          inertiaProperty({.key = "inertia",
                           .fallback = "required unless driven",
                           .meaning = "moment of inertia of a free pulley (with everything "
                                      "rigidly coupled to it)"}),
          loadProperty("pulley"),
      }};
  return s;
}

PropertySchema drivenProperty(const std::string& body) {
  return {.key = "driven by",
          .shape = ValueShape::Reference,
          .fallback = "—",
          .meaning = body +
                     ": rotation prescribed by excitation `E` (`driven by E`); `driven` "
                     "alone is uniform rotation"};
}

bool drivenBy(PropertyReader& r, CheckContext& c, const ast::Declaration& d,
              const std::string& body, const std::string& inertia,
              std::function<void(int)> setExcitation) {
  const ast::Property* driven = r.find("driven by");
  if (!driven) {
    if (!r.has("inertia")) {
      c.diagnostics.report(Code::MissingProperty, d.closeLocation,
                           d.kind + " `" + d.name + "` needs `inertia` (a free " + d.kind +
                               ", e.g. `inertia = " + inertia + "`) or `driven by` (" + body +
                               ", whose rotation is prescribed)");
    }
    return false;
  }
  if (driven->value) {
    const ast::NameRef excitation{std::get<ast::NameValue>(driven->value->kind).name,
                                  driven->value->location};
    c.refer("excitation", excitation, std::move(setExcitation));
  }
  for (const char* key : {"inertia", "load"}) {
    if (const ast::Property* extra = r.find(key)) {
      c.diagnostics.report(Code::ConflictingProperties, extra->keyLocation,
                           d.kind + " `" + d.name + "` is driven (its rotation is prescribed); `" +
                               key + "` has no effect on it");
      c.diagnostics.note(driven->keyLocation, "driven here");
    }
  }
  return true;
}

// A load given as the power the accessory takes (`load = 1.3 kW`).
namespace {
const PropertySchema& powerLoad() {
  static const PropertySchema p{
      .key = "load", .unit = "kW", .least = -1e6, .most = 1e6, .range = "a load power"};
  return p;
}
}  // namespace

PropertySchema loadProperty(const std::string& body) {
  return {.key = "load",
          .shape = ValueShape::QuantityOrTable,
          .unit = "N*m",
          .least = -1e4,
          .most = 1e4,
          .range = "a load torque",
          .fallback = "none",
          .meaning = "load torque, opposing the nominal rotation; a table over time, over the " +
                     body +
                     "'s angle (one revolution), over its own speed, or over the engine speed "
                     "(`table(engine)`, of torques or powers); or the power it takes (`1.3 kW`: "
                     "P / ω at each operating point's nominal speed ω)",
          .keywords = {"time", "angle", "speed", "engine"},
          .orAlso = "power (`kW`)"};
}

ir::LoadTorque loadTorque(PropertyReader& r, const ast::Property& p) {
  ir::LoadTorque load;
  load.location = p.value ? p.value->location : p.keyLocation;
  if (p.value && std::holds_alternative<ast::TableValue>(p.value->kind)) {
    TableOver over{};
    bool power = false;
    if (auto t = r.table(p, over, powerLoad(), power)) {
      if (power && over != TableOver::Engine) {
        r.diagnostics().report(Code::DimensionMismatch, p.value->location,
                               "a table of powers is over the engine speed, `table(engine)`; "
                               "a `table(" +
                                   std::string(over == TableOver::Time    ? "time"
                                               : over == TableOver::Angle ? "angle"
                                                                          : "speed") +
                                   ")` of a load holds torques");
        return load;
      }
      load.kind = over == TableOver::Time    ? ir::LoadTorque::Kind::OverTime
                  : over == TableOver::Angle ? ir::LoadTorque::Kind::OverAngle
                  : over == TableOver::Speed ? ir::LoadTorque::Kind::OverSpeed
                  : power                    ? ir::LoadTorque::Kind::PowerOverEngineSpeed
                                             : ir::LoadTorque::Kind::OverEngineSpeed;
      load.table = std::move(*t);
    }
    return load;
  }
  bool power = false;
  if (const auto m = r.eitherOf("load", powerLoad(), power)) {
    load.kind = power ? ir::LoadTorque::Kind::Power : ir::LoadTorque::Kind::Constant;
    load.constant = *m;
  }
  return load;
}

namespace {
// The pulley's size: its pitch `radius` or `diameter`, or its
// `effective_diameter` (converted by `resolved`); one of them, a second is
// an error at the second, with a note at the first.
void readSize(const ast::Declaration& d, PropertyReader& r, Diagnostics& diagnostics,
              ir::Pulley& p) {
  const ast::Property* given = r.firstOf({"radius", "diameter", "effective_diameter"},
                                        "give the size of pulley `" + d.name + "`");
  p.radius = 1;
  if (!given) {
    diagnostics.report(Code::MissingProperty, d.closeLocation,
                       "pulley `" + d.name +
                           "` needs its size: `radius` (pitch, e.g. `radius = 40 mm`), "
                           "`diameter` or `effective_diameter`");
    return;
  }
  const std::string& key = given->key;
  p.radiusLocation = given->keyLocation;
  const double size = r.quantity(key).value_or(key == "radius" ? 1 : 2);
  if (key == "effective_diameter")
    p.effectiveRadius = size / 2;
  else
    p.radius = key == "radius" ? size : size / 2;
}
}  // namespace

void resolved(CheckContext& c) {
  const ir::Belt& belt = c.model.belt;
  for (ir::Pulley& p : c.model.pulleys) {
    if (!(p.effectiveRadius > 0)) continue;
    if (!belt.pitchOffset) {
      // (A `pitch_offset` given with a wrong value has its own error.)
      if (belt.location.valid() && !belt.pitchOffsetLocation.valid())
        c.diagnostics.report(Code::MissingProperty, p.radiusLocation,
                             "an `effective_diameter` needs the belt's `pitch_offset` (e.g. "
                             "`pitch_offset = 0.9 mm`) to give the pitch diameter");
      continue;
    }
    // The pitch line lies h outside the effective line on an inner pulley;
    // on a back-side pulley the belt lies the other way round.
    const double h = *belt.pitchOffset;
    p.radius = p.side == ir::Side::Inner ? p.effectiveRadius + h : p.effectiveRadius - h;
    if (!(p.radius >= 1e-3)) {
      c.diagnostics.report(Code::OutOfRange, p.radiusLocation,
                           "pulley `" + p.name + "` of effective diameter " +
                               rt::formatShort(2e3 * p.effectiveRadius, 4) +
                               " mm on the back side has a pitch radius of " +
                               rt::formatShort(1e3 * p.radius, 4) +
                               " mm with the belt's pitch offset of " +
                               rt::formatShort(1e3 * h, 4) + " mm; it must be at least 1 mm");
      p.radius = 1;
    }
  }
}

void check(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, schema());
  const std::size_t index = c.model.pulleys.size();
  ir::Pulley p;
  p.name = d.name;
  p.location = d.nameLocation;
  if (const auto arm = r.name("on")) {
    // Every pulley `on` a tensioner gets its centre from the arm; every
    // tensioner carries exactly one pulley (tensioner::resolved).
    c.refer("tensioner", *arm, [&c, index, location = arm->location](int t) {
      ir::Pulley& pulley = c.model.pulleys[index];
      ir::Tensioner& tensioner = c.model.tensioners[static_cast<std::size_t>(t)];
      if (tensioner.pulley >= 0) {
        c.diagnostics.report(Code::SecondDeclaration, location,
                             "tensioner `" + tensioner.name + "` already carries pulley `" +
                                 c.model.pulleys[static_cast<std::size_t>(tensioner.pulley)].name +
                                 "`");
        return;
      }
      pulley.tensioner = t;
      tensioner.pulley = static_cast<int>(index);
      pulley.center = {tensioner.pivot.x + tensioner.armLength * std::cos(tensioner.nominalAngle),
                       tensioner.pivot.y + tensioner.armLength * std::sin(tensioner.nominalAngle)};
    });
    if (const ast::Property* center = r.find("center")) {
      c.diagnostics.report(Code::ConflictingProperties, center->keyLocation,
                           "pulley `" + d.name + "` turns on tensioner `" + arm->name +
                               "`, whose arm places its centre; `center` cannot be given too");
    }
  } else {
    if (!r.has("center")) r.missing("center");
    if (const auto center = r.vector("center")) p.center = *center;
  }
  readSize(d, r, c.diagnostics, p);
  if (const auto side = r.keyword("side")) p.side = *side == 0 ? ir::Side::Inner : ir::Side::Back;
  if (const auto slip = r.keyword("slip")) {
    p.slip = *slip == 0   ? ir::SlipModel::None
             : *slip == 1 ? ir::SlipModel::Capstan
                          : ir::SlipModel::Creep;
    p.slipLocation = r.find("slip")->keyLocation;
  }
  if (r.has("friction")) {
    p.friction = r.quantity("friction").value_or(0);
    p.frictionLocation = r.find("friction")->value->location;
  }
  p.prescribed = drivenBy(r, c, d, "the crank", "2e-4 kg*m^2",
                          [&c, index](int e) { c.model.pulleys[index].excitation = e; });
  if (!p.prescribed) {
    p.inertia = r.quantity("inertia").value_or(1);
    if (const ast::Property* load = r.find("load")) p.load = loadTorque(r, *load);
  }
  c.noBlocks(d);
  r.finish();
  c.model.pulleys.push_back(std::move(p));
}

}  // namespace beltc::elements::pulley

// The design as the terminal shows it, as design.csv and as design.json
// (docs/design.md says what each figure is).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/output.hpp"
#include "design/design.hpp"
#include "design/text.hpp"

namespace beltc::design {

std::string fixed(double value, int decimals) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.starts_with("-") && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

namespace {

std::string pointText(rt::Point p) {
  return "(" + fixed(p.x * 1e3, 2) + ", " + fixed(p.y * 1e3, 2) + ")";
}

std::string effectiveLengthText(const DriveDesign& d, double pitchLength) {
  return d.pitchOffset
             ? ", effective " +
                   fixed((pitchLength - 2 * std::numbers::pi * *d.pitchOffset) * 1e3, 2) + " mm"
             : std::string();
}

// Columns with a header of a name and a unit line; the first left-aligned,
// the others right-aligned.
class Table {
 public:
  Table(std::vector<std::string> names, std::vector<std::string> units)
      : names_(std::move(names)), units_(std::move(units)) {}
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void print(std::ostream& out, const std::string& indent) const {
    std::vector<std::size_t> width(names_.size(), 0);
    const auto widen = [&](const std::vector<std::string>& cells) {
      for (std::size_t i = 0; i < cells.size(); ++i)
        width[i] = std::max(width[i], utf8Length(cells[i]));
    };
    widen(names_);
    widen(units_);
    for (const auto& r : rows_) widen(r);
    const auto line = [&](const std::vector<std::string>& cells) {
      std::string text = indent;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string pad(width[i] - utf8Length(cells[i]), ' ');
        text += i == 0 ? cells[i] + pad : "  " + pad + cells[i];
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      out << text << "\n";
    };
    line(names_);
    line(units_);
    for (const auto& r : rows_) line(r);
  }

 private:
  static std::size_t utf8Length(const std::string& s) {
    std::size_t n = 0;
    for (const unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  }
  std::vector<std::string> names_, units_;
  std::vector<std::vector<std::string>> rows_;
};

std::string pointTitle(const OperatingPointDesign& p) {
  return p.analysis + " at " + rt::speedLabel(p.crankSpeed) + " rpm" +
         (p.uniformCrank ? " (no excitation)" : "");
}

}  // namespace

std::string table(const DriveDesign& d) {
  std::ostringstream out;
  out << d.name << ": static design of " << d.sourceFile << "\n";
  out << "belt " << d.beltName << ": pitch length " << fixed(d.nominalLength * 1e3, 2)
      << " mm in the nominal layout" << effectiveLengthText(d, d.nominalLength) << "; unstretched "
      << fixed(d.freeLength * 1e3, 2) << " mm" << effectiveLengthText(d, d.freeLength) << "\n";
  if (d.friction > 0)
    out << "friction coefficient μ = " << rt::formatShort(d.friction, 4) << " (the back "
        << rt::formatShort(d.backFriction, 4)
        << "): slip margin = e^(μβ) over the tension ratio a pulley needs; torque margin = the "
           "effective tension it can pass over the one it passes\n";
  else
    out << "no friction coefficient (the belt's `friction`): no slip margins\n";
  for (const OperatingPointDesign& p : d.points) {
    out << "\n" << pointTitle(p) << ": " << (p.closes() ? "closes" : "does not close") << "\n";
    for (const std::string& problem : p.problems) out << "  - " << problem << "\n";
    if (!p.solved || p.spans.empty()) continue;
    out << "  belt speed " << fixed(p.beltSpeed, 2) << " m/s, m'v² " << fixed(p.centrifugal, 2)
        << " N; pitch length " << fixed(p.beltLength * 1e3, 2) << " mm"
        << effectiveLengthText(d, p.beltLength) << "\n";
    Table spans({"span", "length", "leaves at", "arrives at", "tension", "less m'v²"},
                {"", "[mm]", "[mm]", "[mm]", "[N]", "[N]"});
    for (const SpanDesign& s : p.spans)
      spans.row({s.name, fixed(s.length * 1e3, 2), pointText(s.leavePoint),
                 pointText(s.arrivePoint), fixed(s.tension, 1),
                 fixed(s.tensionLessCentrifugal, 1)});
    spans.print(out, "  ");
    Table pulleys({"pulley", "wrap", "hub load", "direction", "F_t - F_s", "ratio", "μ", "e^(μβ)",
                   "slip margin", "torque margin"},
                  {"", "[deg]", "[N]", "[deg]", "[N]", "", "", "", "", ""});
    for (const PulleyDesign& q : p.pulleys)
      pulleys.row({q.name, fixed(q.wrap / kDegree, 2), fixed(q.hubLoad, 1),
                   fixed(q.hubDirection / kDegree, 2), fixed(q.effectiveTension, 1),
                   fixed(q.requiredRatio, 3), q.friction > 0 ? fixed(q.friction, 3) : "-",
                   q.capstanLimit ? fixed(*q.capstanLimit, 3) : "-",
                   q.slipMargin ? fixed(*q.slipMargin, 2) : "-",
                   q.torqueMargin ? fixed(*q.torqueMargin, 2) : "-"});
    pulleys.print(out, "  ");
    if (p.tensioners.empty()) continue;
    const bool struts = std::any_of(p.tensioners.begin(), p.tensioners.end(),
                                    [](const TensionerDesign& t) { return t.hydraulic; });
    std::vector<std::string> names = {"tensioner",   "angle",        "centre",
                                      "to free arm", "to load stop", "spring torque"};
    std::vector<std::string> units = {"", "[deg]", "[mm]", "[deg]", "[deg]", "[N*m]"};
    if (struts) {
      names.push_back("strut force");
      units.push_back("[N]");
    }
    names.push_back("take-up");
    units.push_back("[mm/deg]");
    Table arms(names, units);
    for (const TensionerDesign& t : p.tensioners) {
      std::vector<std::string> cells = {t.name,
                                        fixed(t.angle / kDegree, 3),
                                        pointText(t.center),
                                        t.toFreeArm ? fixed(*t.toFreeArm / kDegree, 2) : "-",
                                        t.toLoadStop ? fixed(*t.toLoadStop / kDegree, 2) : "-",
                                        fixed(t.springTorque, 2)};
      if (struts) cells.push_back(t.hydraulic ? fixed(t.strutForce, 1) : "-");
      cells.push_back(fixed(t.takeUp * 1e3 * kDegree, 3));
      arms.row(std::move(cells));
    }
    arms.print(out, "  ");
  }
  return out.str();
}

namespace {

// design.csv: one quantity per row, in the unit of its row.
class CsvRows {
 public:
  explicit CsvRows(std::string& text) : text_(text) {
    text_ += "analysis,speed [rpm],element,quantity,unit,value\n";
  }
  void at(const OperatingPointDesign* p) { point_ = p; }
  void text(const std::string& element, const std::string& quantity, const std::string& unit,
            const std::string& value) {
    const std::vector<std::string> cells = {point_ ? point_->analysis : "",
                                            point_ ? rt::speedLabel(point_->crankSpeed) : "",
                                            element,
                                            quantity,
                                            unit,
                                            value};
    for (std::size_t i = 0; i < cells.size(); ++i)
      text_ += (i ? "," : "") + rt::csvEscape(cells[i]);
    text_ += "\n";
  }
  void number(const std::string& element, const std::string& quantity, const std::string& unit,
              double value) {
    text(element, quantity, unit,
         std::isinf(value) ? (value > 0 ? "inf" : "-inf") : rt::roundTrip(value));
  }
  void point(const std::string& element, const std::string& quantity, rt::Point p) {
    number(element, quantity + " x", "mm", p.x * 1e3);
    number(element, quantity + " y", "mm", p.y * 1e3);
  }

 private:
  std::string& text_;
  const OperatingPointDesign* point_ = nullptr;
};

}  // namespace

std::string csv(const DriveDesign& d) {
  std::string text;
  CsvRows rows(text);
  const std::string belt = "belt " + d.beltName;
  rows.number(belt, "nominal pitch length", "mm", d.nominalLength * 1e3);
  rows.number(belt, "unstretched pitch length", "mm", d.freeLength * 1e3);
  if (d.pitchOffset) rows.number(belt, "pitch offset", "mm", *d.pitchOffset * 1e3);
  if (d.friction > 0) rows.number(belt, "friction coefficient", "", d.friction);
  if (d.backFriction > 0) rows.number(belt, "back friction coefficient", "", d.backFriction);
  for (const OperatingPointDesign& p : d.points) {
    rows.at(&p);
    rows.text("", "status", "", p.closes() ? "closes" : "does not close");
    for (const std::string& problem : p.problems) rows.text("", "problem", "", problem);
    if (!p.solved || p.spans.empty()) continue;
    rows.number(belt, "speed", "m/s", p.beltSpeed);
    rows.number(belt, "centrifugal tension", "N", p.centrifugal);
    rows.number(belt, "pitch length", "mm", p.beltLength * 1e3);
    for (const SpanDesign& s : p.spans) {
      const std::string e = "span " + s.name;
      rows.number(e, "length", "mm", s.length * 1e3);
      rows.point(e, "leaves at", s.leavePoint);
      rows.point(e, "arrives at", s.arrivePoint);
      rows.number(e, "tension", "N", s.tension);
      rows.number(e, "tension less m'v^2", "N", s.tensionLessCentrifugal);
    }
    for (const PulleyDesign& q : p.pulleys) {
      const std::string e = "pulley " + q.name;
      rows.point(e, "centre", q.center);
      rows.number(e, "wrap", "deg", q.wrap / kDegree);
      rows.number(e, "hub load", "N", q.hubLoad);
      rows.number(e, "hub load direction", "deg", q.hubDirection / kDegree);
      rows.number(e, "effective tension", "N", q.effectiveTension);
      rows.number(e, "required tension ratio", "", q.requiredRatio);
      if (q.friction > 0) rows.number(e, "friction coefficient", "", q.friction);
      if (q.capstanLimit) rows.number(e, "capstan limit", "", *q.capstanLimit);
      if (q.slipMargin) rows.number(e, "slip margin", "", *q.slipMargin);
      if (q.torqueMargin) rows.number(e, "torque margin", "", *q.torqueMargin);
    }
    for (const TensionerDesign& t : p.tensioners) {
      const std::string e = "tensioner " + t.name;
      rows.number(e, "arm angle", "deg", t.angle / kDegree);
      rows.point(e, "pulley centre", t.center);
      if (t.toFreeArm) rows.number(e, "to free arm", "deg", *t.toFreeArm / kDegree);
      if (t.toLoadStop) rows.number(e, "to load stop", "deg", *t.toLoadStop / kDegree);
      rows.number(e, "spring torque", "N*m", t.springTorque);
      if (t.hydraulic) rows.number(e, "strut force", "N", t.strutForce);
      rows.number(e, "take-up", "mm/deg", t.takeUp * 1e3 * kDegree);
    }
  }
  return text;
}

namespace {

using Json = nlohmann::ordered_json;

// Infinite and absent numbers are null.
Json number(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}
Json number(const std::optional<double>& value, double scale = 1) {
  return value ? number(*value * scale) : Json(nullptr);
}
Json millimetres(rt::Point p) {
  return Json::array({p.x * 1e3, p.y * 1e3});
}

}  // namespace

std::string json(const DriveDesign& d, std::string_view version) {
  Json points = Json::array();
  for (const OperatingPointDesign& p : d.points) {
    Json o = {
        {"analysis", p.analysis},        {"speed_rpm", std::stod(rt::speedLabel(p.crankSpeed))},
        {"excitation", !p.uniformCrank}, {"closes", p.closes()},
        {"problems", p.problems},        {"equilibrium", p.solved}};
    if (p.solved && !p.spans.empty()) {
      o["belt_speed_m_per_s"] = p.beltSpeed;
      o["centrifugal_tension_N"] = p.centrifugal;
      o["pitch_length_mm"] = p.beltLength * 1e3;
      Json& spans = o["spans"] = Json::array();
      for (const SpanDesign& s : p.spans)
        spans.push_back({{"name", s.name},
                         {"length_mm", s.length * 1e3},
                         {"leaves_at_mm", millimetres(s.leavePoint)},
                         {"arrives_at_mm", millimetres(s.arrivePoint)},
                         {"tension_N", number(s.tension)},
                         {"tension_less_centrifugal_N", number(s.tensionLessCentrifugal)}});
      Json& pulleys = o["pulleys"] = Json::array();
      for (const PulleyDesign& q : p.pulleys)
        pulleys.push_back({{"name", q.name},
                           {"centre_mm", millimetres(q.center)},
                           {"wrap_deg", q.wrap / kDegree},
                           {"hub_load_N", number(q.hubLoad)},
                           {"hub_load_direction_deg", number(q.hubDirection / kDegree)},
                           {"effective_tension_N", number(q.effectiveTension)},
                           {"required_tension_ratio", number(q.requiredRatio)},
                           {"friction", q.friction > 0 ? Json(q.friction) : Json(nullptr)},
                           {"capstan_limit", number(q.capstanLimit)},
                           {"slip_margin", number(q.slipMargin)},
                           {"torque_margin", number(q.torqueMargin)}});
      Json& arms = o["tensioners"] = Json::array();
      for (const TensionerDesign& t : p.tensioners)
        arms.push_back({{"name", t.name},
                        {"type", t.hydraulic ? "hydraulic" : "mechanical"},
                        {"arm_angle_deg", t.angle / kDegree},
                        {"pulley_centre_mm", millimetres(t.center)},
                        {"to_free_arm_deg", number(t.toFreeArm, 1 / kDegree)},
                        {"to_load_stop_deg", number(t.toLoadStop, 1 / kDegree)},
                        {"spring_torque_Nm", number(t.springTorque)},
                        {"strut_force_N", t.hydraulic ? number(t.strutForce) : Json(nullptr)},
                        {"take_up_mm_per_deg", t.takeUp * 1e3 * kDegree}});
    }
    points.push_back(std::move(o));
  }
  const Json document = {
      {"drive", d.name},
      {"source", d.sourceFile},
      {"source_hash", d.sourceHash},
      {"beltc", std::string(version)},
      {"belt",
       {{"name", d.beltName},
        {"nominal_pitch_length_mm", d.nominalLength * 1e3},
        {"unstretched_pitch_length_mm", d.freeLength * 1e3},
        {"pitch_offset_mm", number(d.pitchOffset, 1e3)},
        {"friction", d.friction > 0 ? Json(d.friction) : Json(nullptr)},
        {"back_friction", d.backFriction > 0 ? Json(d.backFriction) : Json(nullptr)}}},
      {"closes", d.closes()},
      {"operating_points", std::move(points)}};
  return document.dump(2) + "\n";
}

}  // namespace beltc::design

#include "compiler/description.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace beltc {

namespace {
using Json = nlohmann::ordered_json;

double mm(double metres) {
  return metres * 1e3;
}
double degrees(double rad) {
  return rad * 180 / std::numbers::pi;
}
Json point(const ir::Vec2& v) {
  return Json::array({mm(v.x), mm(v.y)});
}

const char* slipName(ir::SlipModel s) {
  switch (s) {
    case ir::SlipModel::Capstan:
      return "capstan";
    case ir::SlipModel::Creep:
      return "creep";
    default:
      return "none";
  }
}

std::string bodyName(const ir::Model& m, const ir::Body& b) {
  return b.kind == ir::Body::Kind::Pulley ? m.pulleys[static_cast<std::size_t>(b.index)].name
                                          : m.rotors[static_cast<std::size_t>(b.index)].name;
}

// Names are the drive file's bytes: invalid UTF-8 is replaced, not thrown at.
std::string dumped(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// An entry on as few lines of at most 100 characters as its members fill.
std::string entry(const Json& j) {
  std::string text = "    {";
  std::size_t column = text.size();
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    const std::string member = (first ? "" : ",") + dumped(Json(key)) + ":" + dumped(value);
    if (!first && column + member.size() > 98) {
      text += ",\n     ";
      column = 5;
      const std::string rest = member.substr(1);
      text += rest;
      column += rest.size();
    } else {
      text += member;
      column += member.size();
    }
    first = false;
  }
  return text + "}";
}

void list(std::string& text, const char* key, const std::vector<Json>& entries, bool last) {
  text += "  \"" + std::string(key) + "\": [";
  for (std::size_t i = 0; i < entries.size(); ++i)
    text += std::string(i ? "," : "") + "\n" + entry(entries[i]);
  text += entries.empty() ? "]" : "\n  ]";
  text += last ? "\n" : ",\n";
}
}  // namespace

std::string driveDescription(const ir::Model& m) {
  std::vector<Json> elements, pulleys, tensioners, spans, couplings;
  for (const ir::Pulley& p : m.pulleys) {
    elements.push_back({{"name", p.name}, {"kind", "pulley"}});
    Json j = {{"name", p.name},
              {"centre_mm", point(p.center)},
              {"radius_mm", mm(p.radius)},
              {"side", p.side == ir::Side::Back ? "back" : "inner"},
              {"rotation", p.rotationSense > 0 ? "counter-clockwise" : "clockwise"},
              {"crank", p.prescribed},
              {"tensioner", p.tensioner >= 0
                                ? Json(m.tensioners[static_cast<std::size_t>(p.tensioner)].name)
                                : Json()},
              {"slip", slipName(p.slip)},
              {"wrap_deg", degrees(p.wrapAngle)}};
    pulleys.push_back(std::move(j));
  }
  for (const ir::Tensioner& t : m.tensioners) {
    elements.push_back({{"name", t.name}, {"kind", "tensioner"}});
    Json stops;
    if (t.stops) stops = Json::array({degrees(t.stops->min), degrees(t.stops->max)});
    Json j = {{"name", t.name},
              {"type", t.hydraulic() ? "hydraulic" : "mechanical"},
              {"pulley",
               t.pulley >= 0 ? Json(m.pulleys[static_cast<std::size_t>(t.pulley)].name) : Json()},
              {"pivot_mm", point(t.pivot)},
              {"arm_length_mm", mm(t.armLength)},
              {"nominal_angle_deg", degrees(t.nominalAngle)},
              {"stops_deg", stops},
              {"locked", t.locked}};
    if (const ir::HydraulicStrut* s = t.strut()) {
      j["strut_attachment_mm"] = mm(s->attachment);
      j["strut_anchor_mm"] = point(s->anchor);
    }
    tensioners.push_back(std::move(j));
  }
  for (const ir::Rotor& r : m.rotors) elements.push_back({{"name", r.name}, {"kind", "rotor"}});
  for (const ir::Coupling& c : m.couplings) {
    elements.push_back({{"name", c.name}, {"kind", c.keyword()}});
    couplings.push_back({{"name", c.name},
                         {"kind", c.keyword()},
                         {"from", bodyName(m, c.driving)},
                         {"to", bodyName(m, c.driven)}});
  }
  for (const ir::Span& s : m.spans) {
    elements.push_back({{"name", s.name}, {"kind", "span"}});
    spans.push_back({{"name", s.name},
                     {"from", m.pulleys[static_cast<std::size_t>(s.from)].name},
                     {"to", m.pulleys[static_cast<std::size_t>(s.to)].name},
                     {"leaves_at_mm", point(s.leavePoint)},
                     {"arrives_at_mm", point(s.arrivePoint)}});
  }
  const Json belt = {{"name", m.belt.name},
                     {"mass_per_length_kg_per_m", m.belt.massPerLength},
                     {"circulates", m.loopSense > 0 ? "counter-clockwise" : "clockwise"}};
  std::string text = "{\n  \"belt\": " + entry(belt).substr(4) + ",\n";
  list(text, "elements", elements, false);
  list(text, "pulleys", pulleys, false);
  list(text, "tensioners", tensioners, false);
  list(text, "spans", spans, false);
  list(text, "couplings", couplings, true);
  return text + "}";
}

}  // namespace beltc

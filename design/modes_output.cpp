// The modes as the terminal shows them, as modes.csv, campbell.csv and
// modes.json (docs/modes.md says what each figure is).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/model.hpp"
#include "beltc/runtime/output.hpp"
#include "design/modes.hpp"
#include "design/text.hpp"

namespace beltc::design {

namespace {

std::string rpm(double crankSpeed) {
  return rt::speedLabel(crankSpeed);
}

std::string setTitle(bool stuck) {
  return stuck ? "arms stuck" : "arms free";
}

// The coordinates that move at least a tenth as much as the one that moves
// most, largest first.
std::string shapeText(const Mode& mode) {
  std::vector<const ModeShareOfBody*> shares;
  for (const ModeShareOfBody& s : mode.shape)
    if (std::abs(s.amplitude) >= 0.1) shares.push_back(&s);
  std::stable_sort(shares.begin(), shares.end(), [](const auto* a, const auto* b) {
    return std::abs(a->amplitude) > std::abs(b->amplitude);
  });
  std::string text;
  for (const ModeShareOfBody* s : shares)
    text += (text.empty() ? "" : ", ") + s->element + " " + s->coordinate + " " +
            fixed(s->amplitude, 2);
  return text;
}

void setTable(std::string& text, const ModeSet& set, bool stuck) {
  text += "  " + setTitle(stuck) + ":\n";
  if (set.modes.empty()) text += "    no oscillating mode\n";
  for (std::size_t k = 0; k < set.modes.size(); ++k) {
    const Mode& m = set.modes[k];
    char line[96];
    std::snprintf(line, sizeof line, "    %2zu  %9s Hz  damping %6s  ", k + 1,
                  fixed(m.frequency, 2).c_str(), fixed(m.dampingRatio, 4).c_str());
    text += line + shapeText(m) + "\n";
  }
  if (!set.decayRates.empty()) {
    text += "    without oscillation (1/s):";
    for (const double r : set.decayRates) text += " " + fixed(r, 3);
    text += "\n";
  }
}

}  // namespace

std::string modesTable(const DriveModes& d) {
  std::string text = "Linear modes of " + d.name + " (" + d.sourceFile + ")\n";
  text += "Excitation orders:";
  if (d.orders.empty()) text += " none (uniform crank rotation)";
  for (const double k : d.orders) text += " " + rt::roundTrip(k);
  text += "\n";
  for (const OperatingPointModes& p : d.points) {
    text += "\n" + p.analysis + " at " + rpm(p.crankSpeed) + " rpm\n";
    if (!p.solved) {
      text += "  no linearisation: " + p.problem + "\n";
      continue;
    }
    if (!p.problem.empty()) text += "  note: " + p.problem + "\n";
    setTable(text, p.free, false);
    if (d.hasTensioners) setTable(text, p.stuck, true);
  }
  if (!d.resonances.empty()) {
    text += "\nResonances (engine order k meets mode m: k n / 60 = f):\n";
    for (const Resonance& r : d.resonances)
      text += "  " + r.analysis + ", " + setTitle(r.set == "stuck") + ", mode " +
              std::to_string(r.mode) + ", order " + rt::roundTrip(r.order) + ": " +
              fixed(r.crankSpeed * 60 / (2 * std::numbers::pi), 0) + " rpm (" +
              fixed(r.frequency, 2) + " Hz)\n";
  }
  return text;
}

namespace {

// f(cells, mode) for every mode, cells its campbell.csv row: analysis,
// speed, set, number, frequency, damping ratio.
template <class F>
void forEachMode(const DriveModes& d, F f) {
  for (const OperatingPointModes& p : d.points)
    for (const bool stuck : {false, true}) {
      const std::vector<Mode>& modes = stuck ? p.stuck.modes : p.free.modes;
      for (std::size_t k = 0; k < modes.size(); ++k)
        f(rt::csvEscape(p.analysis) + "," + rpm(p.crankSpeed) + "," + (stuck ? "stuck" : "free") +
              "," + std::to_string(k + 1) + "," + rt::roundTrip(modes[k].frequency) + "," +
              rt::roundTrip(modes[k].dampingRatio),
          modes[k]);
    }
}

}  // namespace

std::string modesCsv(const DriveModes& d) {
  std::string text =
      "analysis,speed [rpm],set,mode,frequency [Hz],damping ratio,element,coordinate,amplitude\n";
  forEachMode(d, [&](const std::string& cells, const Mode& mode) {
    for (const ModeShareOfBody& s : mode.shape)
      text += cells + "," + rt::csvEscape(s.element) + "," + rt::csvEscape(s.coordinate) + "," +
              rt::roundTrip(s.amplitude) + "\n";
  });
  return text;
}

std::string campbellCsv(const DriveModes& d) {
  std::string text = "analysis,speed [rpm],set,mode,frequency [Hz],damping ratio\n";
  forEachMode(d, [&](const std::string& cells, const Mode&) { text += cells + "\n"; });
  return text;
}

std::vector<std::pair<std::string, std::string>> modesFiles(const DriveModes& d,
                                                            std::string_view version) {
  return {{std::string(rt::kModesFiles[0]), modesCsv(d)},
          {std::string(rt::kModesFiles[1]), campbellCsv(d)},
          {std::string(rt::kModesFiles[2]), modesJson(d, version)}};
}

std::string modesJson(const DriveModes& d, std::string_view version) {
  using Json = nlohmann::ordered_json;
  const auto setJson = [](const ModeSet& set) {
    Json modes = Json::array();
    for (const Mode& m : set.modes) {
      Json shape = Json::array();
      for (const ModeShareOfBody& s : m.shape)
        shape.push_back(
            {{"element", s.element}, {"coordinate", s.coordinate}, {"amplitude", s.amplitude}});
      modes.push_back(
          {{"frequency_Hz", m.frequency}, {"damping_ratio", m.dampingRatio}, {"shape", shape}});
    }
    return Json{{"modes", modes}, {"decay_rates_per_s", set.decayRates}};
  };
  Json points = Json::array();
  for (const OperatingPointModes& p : d.points) {
    Json o = {{"analysis", p.analysis},
              {"speed_rpm", std::stod(rpm(p.crankSpeed))},
              {"linearised", p.solved},
              {"problem", p.problem}};
    if (p.solved) {
      o["arms_free"] = setJson(p.free);
      if (d.hasTensioners) o["arms_stuck"] = setJson(p.stuck);
    }
    points.push_back(o);
  }
  Json resonances = Json::array();
  for (const Resonance& r : d.resonances)
    resonances.push_back({{"analysis", r.analysis},
                          {"set", r.set},
                          {"mode", r.mode},
                          {"order", r.order},
                          {"speed_rpm", r.crankSpeed * 60 / (2 * std::numbers::pi)},
                          {"frequency_Hz", r.frequency}});
  const Json j = {{"beltc", version},
                  {"drive", d.name},
                  {"source", d.sourceFile},
                  {"source_hash", d.sourceHash},
                  {"excitation_orders", d.orders},
                  {"operating_points", points},
                  {"resonances", resonances}};
  return j.dump(2) + "\n";
}

}  // namespace beltc::design

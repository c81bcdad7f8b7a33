#include "compiler/units.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>

#include "beltc/runtime/suggest.hpp"

namespace beltc {

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension r;
  for (std::size_t i = 0; i < exponents.size(); ++i) r.exponents[i] = exponents[i] + o.exponents[i];
  return r;
}

Dimension Dimension::operator/(const Dimension& o) const {
  Dimension r;
  for (std::size_t i = 0; i < exponents.size(); ++i) r.exponents[i] = exponents[i] - o.exponents[i];
  return r;
}

Dimension Dimension::power(int sixths) const {
  Dimension r;
  for (std::size_t i = 0; i < exponents.size(); ++i)
    r.exponents[i] = exponents[i] * sixths / kDenominator;
  return r;
}

namespace dim {
Dimension none() {
  return {};
}
Dimension mass() {
  return Dimension::base(0);
}
Dimension length() {
  return Dimension::base(1);
}
Dimension time() {
  return Dimension::base(2);
}
Dimension angle() {
  return Dimension::base(3);
}
Dimension cycles() {
  return Dimension::base(4);
}
Dimension force() {
  return mass() * length() / time() / time();
}
Dimension torque() {
  return force() * length();
}
Dimension inertia() {
  return mass() * length() * length();
}
Dimension angularSpeed() {
  return angle() / time();
}
Dimension massPerLength() {
  return mass() / length();
}
Dimension forceTime() {
  return force() * time();
}
}  // namespace dim

namespace {

struct NamedDimension {
  Dimension dimension;
  const char* description;
};

const std::vector<NamedDimension>& namedDimensions() {
  using namespace dim;
  static const std::vector<NamedDimension> table = {
      {none(), "a plain number"},
      {length(), "a length (e.g. mm)"},
      {angle(), "an angle (e.g. deg)"},
      {time(), "a time (e.g. s, ms)"},
      {mass(), "a mass (e.g. kg)"},
      {cycles(), "a number of engine cycles (e.g. 4 cycles)"},
      {force(), "a force (e.g. N)"},
      {torque(), "a torque (e.g. N*m)"},
      {inertia(), "a moment of inertia (e.g. kg*m^2)"},
      {angularSpeed(), "an angular speed (e.g. rpm)"},
      {none() / time(), "a frequency (e.g. Hz)"},
      {massPerLength(), "a mass per length (e.g. kg/m)"},
      {forceTime(), "a damping coefficient (e.g. N*s)"},
      {length() / time(), "a speed (e.g. m/s)"},
      {force() / length(), "a stiffness (e.g. N/mm)"},
      {torque() / angle(), "a torsional stiffness (e.g. N*m/rad)"},
      {torque() / time(), "a power (e.g. W, kW)"},
  };
  return table;
}

struct UnitEntry {
  const char* symbol;
  double factor;
  Dimension dimension;
};

const std::vector<UnitEntry>& unitTable() {
  using namespace dim;
  constexpr double pi = std::numbers::pi;
  static const std::vector<UnitEntry> table = {
      {"m", 1.0, length()},
      {"cm", 1e-2, length()},
      {"mm", 1e-3, length()},
      {"um", 1e-6, length()},
      {"km", 1e3, length()},
      {"kg", 1.0, mass()},
      {"g", 1e-3, mass()},
      {"t", 1e3, mass()},
      {"s", 1.0, time()},
      {"ms", 1e-3, time()},
      {"us", 1e-6, time()},
      {"min", 60.0, time()},
      {"h", 3600.0, time()},
      {"N", 1.0, force()},
      {"kN", 1e3, force()},
      {"mN", 1e-3, force()},
      {"J", 1.0, torque()},
      {"W", 1.0, torque() / time()},
      {"kW", 1e3, torque() / time()},
      {"Pa", 1.0, force() / length() / length()},
      {"kPa", 1e3, force() / length() / length()},
      {"MPa", 1e6, force() / length() / length()},
      {"GPa", 1e9, force() / length() / length()},
      {"bar", 1e5, force() / length() / length()},
      {"rad", 1.0, angle()},
      {"deg", pi / 180.0, angle()},
      {"rev", 2.0 * pi, angle()},
      {"rpm", 2.0 * pi / 60.0, angle() / time()},
      {"Hz", 1.0, none() / time()},
      {"kHz", 1e3, none() / time()},
      {"%", 1e-2, none()},
      {"cycle", 1.0, cycles()},
      {"cycles", 1.0, cycles()},
  };
  return table;
}

std::string exponentText(int sixths) {
  if (sixths % Dimension::kDenominator == 0)
    return std::to_string(sixths / Dimension::kDenominator);
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer,
                                 static_cast<double>(sixths) / Dimension::kDenominator);
  (void)ec;
  return std::string(buffer, end);
}

}  // namespace

std::string siUnitText(const Dimension& d) {
  static const char* symbols[] = {"kg", "m", "s", "rad", "cycles"};
  std::string numerator, denominator;
  for (std::size_t i = 0; i < d.exponents.size(); ++i) {
    const int e = d.exponents[i];
    if (e == 0) continue;
    std::string& side = e > 0 ? numerator : denominator;
    if (!side.empty()) side += e > 0 ? "*" : "/";
    side += symbols[i];
    const int magnitude = e > 0 ? e : -e;
    if (magnitude != Dimension::kDenominator) side += "^" + exponentText(magnitude);
  }
  if (numerator.empty() && denominator.empty()) return "1";
  if (numerator.empty()) numerator = "1";
  return denominator.empty() ? numerator : numerator + "/" + denominator;
}

std::string describe(const Dimension& d) {
  for (const NamedDimension& n : namedDimensions())
    if (n.dimension == d) return n.description;
  // A torque per rad^e (a one-way clutch's stiffness, M = c psi^e).
  const Dimension perAngle = dim::torque() / d;
  if (perAngle.exponents[3] > 0 && perAngle == dim::angle().power(perAngle.exponents[3])) {
    const std::string e = siUnitText(perAngle).substr(3);  // "^1.5" of "rad^1.5"
    return "a torque per rad" + e + " (e.g. N*m/rad" + e + ")";
  }
  return "a quantity in " + siUnitText(d);
}

std::string describeFound(const Dimension& d) {
  const std::string full = describe(d);
  const std::size_t example = full.find(" (e.g.");
  return example == std::string::npos ? full : full.substr(0, example);
}

std::optional<UnitScale> lookupUnit(std::string_view symbol) {
  for (const UnitEntry& u : unitTable())
    if (symbol == u.symbol) return UnitScale{u.factor, u.dimension};
  return std::nullopt;
}

std::string suggestUnit(std::string_view symbol) {
  static const std::pair<const char*, const char*> common[] = {
      {"Nm", "N*m"},    {"Ns", "N*s"},      {"kgm2", "kg*m^2"}, {"kgm^2", "kg*m^2"},
      {"sec", "s"},     {"msec", "ms"},     {"degree", "deg"},  {"degrees", "deg"},
      {"RPM", "rpm"},   {"rad_s", "rad/s"}, {"mum", "um"},      {"kn", "kN"},
      {"n", "N"},       {"M", "m"},         {"MM", "mm"},       {"Deg", "deg"},
      {"cyc", "cycles"}};
  for (const auto& [wrong, right] : common)
    if (symbol == wrong) return right;
  // A case-insensitive match of a known unit.
  for (const UnitEntry& u : unitTable()) {
    const std::string_view known = u.symbol;
    if (known.size() != symbol.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < known.size() && same; ++i)
      same = std::tolower(static_cast<unsigned char>(known[i])) ==
             std::tolower(static_cast<unsigned char>(symbol[i]));
    if (same) return u.symbol;
  }
  // A typo of a known unit (`rmp`, `nm`).
  std::vector<std::string> symbols;
  for (const UnitEntry& u : unitTable()) symbols.push_back(u.symbol);
  return symbol.size() >= 3 ? rt::closestMatch(symbol, symbols) : std::string();
}

UnitResult evaluateUnit(const std::vector<UnitFactor>& factors) {
  UnitScale total;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const UnitFactor& f = factors[i];
    const std::optional<UnitScale> u = lookupUnit(f.symbol);
    if (!u) {
      std::string message = "unknown unit `" + f.symbol + "`";
      const std::string suggestion = suggestUnit(f.symbol);
      if (!suggestion.empty()) message += "; did you mean `" + suggestion + "`?";
      return {std::nullopt, message, static_cast<int>(i)};
    }
    const double sixths = f.exponent * Dimension::kDenominator;
    if (std::abs(sixths - std::round(sixths)) > 1e-9 || std::abs(f.exponent) > 12) {
      return {std::nullopt, "unit exponent must be a multiple of 1/6 and at most 12",
              static_cast<int>(i)};
    }
    const int power = static_cast<int>(std::lround(sixths));
    const double factor = std::pow(u->factor, f.exponent);
    const Dimension d = u->dimension.power(power);
    if (f.divides) {
      total.factor /= factor;
      total.dimension = total.dimension / d;
    } else {
      total.factor *= factor;
      total.dimension = total.dimension * d;
    }
  }
  return {total, {}, -1};
}

std::optional<std::vector<UnitFactor>> splitUnitText(std::string_view text) {
  std::vector<UnitFactor> factors;
  std::size_t i = 0;
  bool divides = false;
  auto skipSpaces = [&] {
    while (i < text.size() && text[i] == ' ') ++i;
  };
  skipSpaces();
  if (i == text.size()) return std::nullopt;
  while (true) {
    skipSpaces();
    UnitFactor f;
    f.divides = divides;
    f.column = static_cast<int>(i);
    if (i < text.size() && text[i] == '%') {
      f.symbol = "%";
      ++i;
    } else {
      while (i < text.size() &&
             (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_'))
        f.symbol += text[i++];
    }
    if (f.symbol.empty()) return std::nullopt;
    skipSpaces();
    if (i < text.size() && text[i] == '^') {
      ++i;
      skipSpaces();
      const char* begin = text.data() + i;
      const char* end = text.data() + text.size();
      auto [ptr, ec] = std::from_chars(begin, end, f.exponent);
      if (ec != std::errc() || ptr == begin) return std::nullopt;
      i += static_cast<std::size_t>(ptr - begin);
    }
    factors.push_back(f);
    skipSpaces();
    if (i == text.size()) break;
    if (text[i] == '*')
      divides = false;
    else if (text[i] == '/')
      divides = true;
    else
      return std::nullopt;
    ++i;
  }
  return factors;
}

}  // namespace beltc

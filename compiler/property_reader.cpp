#include "compiler/property_reader.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/suggest.hpp"

namespace beltc {
using rt::didYouMean;

std::string writtenAs(const ast::Quantity& q) {
  return "`" + q.numberText + (q.unit.empty() ? "" : " " + q.unit.text) + "`";
}

std::optional<double> toSI(const ast::Quantity& q, const Dimension& expected, std::string_view what,
                           Diagnostics& diagnostics, const ast::Unit* fallbackUnit) {
  const ast::Unit* unit = &q.unit;
  if (unit->empty() && fallbackUnit && !fallbackUnit->empty()) unit = fallbackUnit;
  if (unit->empty()) {
    if (expected.dimensionless()) return q.number;
    diagnostics.report(Code::DimensionMismatch, q.location,
                       std::string(what) + " expects " + describe(expected) + "; `" + q.numberText +
                           "` has no unit");
    return std::nullopt;
  }
  const UnitResult result = evaluateUnit(unit->factors);
  if (!result.scale) {
    const Location at = result.errorFactor >= 0
                            ? unit->factorLocations[static_cast<std::size_t>(result.errorFactor)]
                            : unit->location;
    diagnostics.report(Code::UnknownUnit, at, result.error);
    return std::nullopt;
  }
  if (!(result.scale->dimension == expected)) {
    diagnostics.report(Code::DimensionMismatch, unit->location,
                       std::string(what) + " expects " + describe(expected) + ", found " +
                           describeFound(result.scale->dimension) + " (`" + unit->text + "`)");
    return std::nullopt;
  }
  const double value = q.number * result.scale->factor;
  if (!std::isfinite(value)) {
    diagnostics.report(Code::OutOfRange, q.location, "number " + writtenAs(q) + " is out of range");
    return std::nullopt;
  }
  return value;
}

bool checkBound(double value, const Bound& bound, const ast::Quantity& q, std::string_view what,
                Diagnostics& diagnostics) {
  if (bound.sign == Bound::Sign::Positive && !(value > 0)) {
    diagnostics.report(Code::OutOfRange, q.location,
                       std::string(what) + " must be positive, found " + writtenAs(q));
    return false;
  }
  if (bound.sign == Bound::Sign::NonNegative && !(value >= 0)) {
    diagnostics.report(Code::OutOfRange, q.location,
                       std::string(what) + " must not be negative, found " + writtenAs(q));
    return false;
  }
  if (!(value >= bound.least && value <= bound.most)) {
    diagnostics.report(Code::OutOfRange, q.location,
                       std::string(what) + " of " + writtenAs(q) + " cannot be meant: " +
                           bound.meaning + " lies between " + bound.rangeText(" and "));
    return false;
  }
  return true;
}

PropertyReader::PropertyReader(std::string owner, std::vector<const ast::Property*> properties,
                               Location ownerLocation, Diagnostics& diagnostics,
                               const ElementSchema& schema)
    : owner_(std::move(owner)),
      properties_(std::move(properties)),
      ownerLocation_(ownerLocation),
      diagnostics_(diagnostics),
      schema_(schema) {}

const ast::Property* PropertyReader::find(std::string_view key) {
  const ast::Property* first = nullptr;
  for (const ast::Property* p : properties_) {
    if (p->key != key) continue;
    if (!first) {
      first = p;
      continue;
    }
    if (std::find(reportedTwice_.begin(), reportedTwice_.end(), key) == reportedTwice_.end()) {
      reportedTwice_.emplace_back(key);
      diagnostics_.report(Code::DuplicateProperty, p->keyLocation,
                          "`" + p->key + "` is given twice in " + owner_);
      diagnostics_.note(first->keyLocation, "first given here");
    }
  }
  return first;
}

void PropertyReader::missing(std::string_view key) {
  const std::string_view hint = schema_[key].example;
  std::string message = owner_ + " needs `" + std::string(key) + "`";
  if (!hint.empty()) message += ", e.g. `" + std::string(hint) + "`";
  diagnostics_.report(Code::MissingProperty, ownerLocation_, message);
}

const ast::Property* PropertyReader::firstOf(std::initializer_list<const char*> keys,
                                             std::string_view what) {
  std::vector<const ast::Property*> given;
  for (const char* key : keys)
    if (const ast::Property* p = find(key)) given.push_back(p);
  if (given.empty()) return nullptr;
  std::sort(given.begin(), given.end(), [](const ast::Property* a, const ast::Property* b) {
    return std::pair(a->keyLocation.line, a->keyLocation.column) <
           std::pair(b->keyLocation.line, b->keyLocation.column);
  });
  for (std::size_t i = 1; i < given.size(); ++i) {
    diagnostics_.report(Code::ConflictingProperties, given[i]->keyLocation,
                        "`" + given[i]->key + "` and `" + given[0]->key + "` both " +
                            std::string(what) + "; give one");
    diagnostics_.note(given[0]->keyLocation, "given here");
  }
  return given[0];
}

std::string PropertyReader::valueKind(const ast::Value& v) {
  switch (v.kind.index()) {
    case 0:
      return "a quantity";
    case 1:
      return "a vector";
    case 2:
      return "a list";
    case 3:
      return "a range";
    case 4:
      return "a table";
    case 5:
      return "the name `" + std::get<ast::NameValue>(v.kind).name + "`";
    default:
      return "a string";
  }
}

void PropertyReader::wrongKind(const ast::Property& p, std::string_view expected) {
  const Location at = p.value ? p.value->location : p.keyLocation;
  diagnostics_.report(Code::WrongValueKind, at,
                      "`" + p.key + "` expects " + std::string(expected) + ", found " +
                          (p.value ? valueKind(*p.value) : std::string("nothing")));
}

std::optional<double> PropertyReader::quantity(std::string_view key) {
  return quantityOf(key, schema_[key].dimension());
}

std::optional<double> PropertyReader::quantityOf(std::string_view key, const Dimension& d) {
  const Bound bound = schema_[key].bound();
  const ast::Property* p = find(key);
  if (!p) return std::nullopt;
  const auto* q = p->value ? std::get_if<ast::Quantity>(&p->value->kind) : nullptr;
  if (!q) {
    wrongKind(*p, describe(d));
    return std::nullopt;
  }
  const std::string what = "`" + p->key + "`";
  const std::optional<double> value = toSI(*q, d, what, diagnostics_);
  if (!value || !checkBound(*value, bound, *q, what, diagnostics_)) return std::nullopt;
  return value;
}

std::optional<double> PropertyReader::required(std::string_view key) {
  if (!has(key)) {
    missing(key);
    return std::nullopt;
  }
  return quantity(key);
}

std::optional<double> PropertyReader::duration(std::string_view key, bool& inCycles) {
  const std::vector<Dimension> dims = {dim::cycles(), dim::time()};
  const Bound bound = schema_[key].bound();
  int index = 0;
  const std::optional<double> value = oneOf(key, dims, bound, index);
  if (value) inCycles = index == 0;
  return value;
}

std::optional<double> PropertyReader::eitherOf(std::string_view key,
                                               const PropertySchema& alternative,
                                               bool& isAlternative) {
  const std::vector<Dimension> dims = {schema_[key].dimension(), alternative.dimension()};
  // The bounds of the dimension written (the alternative's if its unit is
  // of that dimension).
  Bound bound = schema_[key].bound();
  if (const ast::Property* p = find(key); p && p->value) {
    const auto* q = std::get_if<ast::Quantity>(&p->value->kind);
    if (q && !q->unit.empty()) {
      const UnitResult unit = evaluateUnit(q->unit.factors);
      if (unit.scale && unit.scale->dimension == dims[1]) bound = alternative.bound();
    }
  }
  int index = 0;
  const std::optional<double> value = oneOf(key, dims, bound, index);
  isAlternative = value && index == 1;
  return value;
}

std::optional<double> PropertyReader::oneOf(std::string_view key,
                                            const std::vector<Dimension>& dims, const Bound& bound,
                                            int& index) {
  const ast::Property* p = find(key);
  if (!p) return std::nullopt;
  const auto* q = p->value ? std::get_if<ast::Quantity>(&p->value->kind) : nullptr;
  std::string expected;
  for (std::size_t i = 0; i < dims.size(); ++i) expected += (i ? " or " : "") + describe(dims[i]);
  if (!q) {
    wrongKind(*p, expected);
    return std::nullopt;
  }
  const std::string what = "`" + p->key + "`";
  if (!q->unit.empty()) {
    const UnitResult unit = evaluateUnit(q->unit.factors);
    if (unit.scale) {
      for (std::size_t i = 0; i < dims.size(); ++i) {
        if (unit.scale->dimension == dims[i]) {
          index = static_cast<int>(i);
          const std::optional<double> value = toSI(*q, dims[i], what, diagnostics_);
          if (!value || !checkBound(*value, bound, *q, what, diagnostics_)) return std::nullopt;
          return value;
        }
      }
      diagnostics_.report(Code::DimensionMismatch, q->unit.location,
                          what + " expects " + expected + ", found " +
                              describeFound(unit.scale->dimension) + " (`" + q->unit.text + "`)");
      return std::nullopt;
    }
  }
  if (q->unit.empty()) {
    diagnostics_.report(Code::DimensionMismatch, q->location,
                        what + " expects " + expected + "; `" + q->numberText + "` has no unit");
    return std::nullopt;
  }
  // An unknown unit: toSI says which.
  (void)toSI(*q, dims.front(), what, diagnostics_);
  return std::nullopt;
}

std::optional<ir::Vec2> PropertyReader::vector(std::string_view key) {
  const Dimension d = schema_[key].dimension();
  const ast::Property* p = find(key);
  if (!p) return std::nullopt;
  const auto* v = p->value ? std::get_if<ast::VectorValue>(&p->value->kind) : nullptr;
  if (!v) {
    wrongKind(*p, "a point `(x, y)` with " + describe(d));
    return std::nullopt;
  }
  const std::string what = "`" + p->key + "`";
  bool ok = true;
  for (const ast::Quantity& c : v->components) {
    if (!c.unit.empty() && !v->unit.empty()) {
      diagnostics_.report(Code::DimensionMismatch, c.unit.location,
                          "give the unit either after each coordinate or once after `)`, not both");
      return std::nullopt;
    }
  }
  const std::optional<double> x = toSI(v->components[0], d, what, diagnostics_, &v->unit);
  ok = ok && x;
  const std::optional<double> y = toSI(v->components[1], d, what, diagnostics_, &v->unit);
  ok = ok && y;
  if (!ok) return std::nullopt;
  return ir::Vec2{*x, *y};
}

std::optional<ast::NameRef> PropertyReader::name(std::string_view key) {
  const ast::Property* p = find(key);
  if (!p) return std::nullopt;
  const auto* n = p->value ? std::get_if<ast::NameValue>(&p->value->kind) : nullptr;
  if (!n) {
    wrongKind(*p, "a name");
    return std::nullopt;
  }
  return ast::NameRef{n->name, p->value->location};
}

std::optional<int> PropertyReader::keyword(std::string_view key) {
  const std::vector<std::string>& keywords = schema_[key].keywords;
  const ast::Property* p = find(key);
  if (!p) return std::nullopt;
  const auto* n = p->value ? std::get_if<ast::NameValue>(&p->value->kind) : nullptr;
  std::string choices;
  for (std::size_t i = 0; i < keywords.size(); ++i)
    choices += (i ? (i + 1 == keywords.size() ? " or `" : ", `") : "`") + keywords[i] + "`";
  if (!n) {
    wrongKind(*p, choices);
    return std::nullopt;
  }
  for (std::size_t i = 0; i < keywords.size(); ++i)
    if (keywords[i] == n->name) return static_cast<int>(i);
  diagnostics_.report(
      Code::UnknownKeyword, p->value->location,
      "`" + p->key + "` is " + choices + ", not `" + n->name + "`" + didYouMean(n->name, keywords));
  return std::nullopt;
}

std::optional<std::string> PropertyReader::string(std::string_view key) {
  const ast::Property* p = find(key);
  if (!p) return std::nullopt;
  const auto* s = p->value ? std::get_if<ast::StringValue>(&p->value->kind) : nullptr;
  if (!s) {
    wrongKind(*p, "a string in double quotes");
    return std::nullopt;
  }
  return s->text;
}

std::optional<ir::Table> PropertyReader::table(const ast::Property& p, TableOver& over) {
  bool unused = false;
  return table(p, over, schema_[p.key], unused);
}

std::optional<ir::Table> PropertyReader::table(const ast::Property& p, TableOver& over,
                                               const PropertySchema& alternative,
                                               bool& isAlternative) {
  const auto& t = std::get<ast::TableValue>(p.value->kind);
  // The values' dimension: the alternative's where the first value's unit
  // is of it.
  isAlternative = false;
  const bool twoKinds = !(alternative.dimension() == schema_[p.key].dimension());
  if (!t.entries.empty() && !t.entries.front().value.unit.empty()) {
    const ast::Quantity& first = t.entries.front().value;
    const UnitResult unit = evaluateUnit(first.unit.factors);
    isAlternative = twoKinds && unit.scale && unit.scale->dimension == alternative.dimension();
    if (twoKinds && unit.scale && !isAlternative &&
        !(unit.scale->dimension == schema_[p.key].dimension())) {
      diagnostics_.report(Code::DimensionMismatch, first.unit.location,
                          "`" + p.key + "` expects " + describe(schema_[p.key].dimension()) +
                              " or " + describe(alternative.dimension()) + ", found " +
                              describeFound(unit.scale->dimension) + " (`" + first.unit.text +
                              "`)");
      return std::nullopt;
    }
  }
  const PropertySchema& values = isAlternative ? alternative : schema_[p.key];
  const Dimension valueDimension = values.dimension();
  const Bound valueBound = values.bound();
  static const std::vector<std::string> overNames = {"speed", "time", "angle", "engine"};
  const std::vector<std::string>& allowedNames = schema_[p.key].keywords;
  std::vector<TableOver> allowed;
  for (const std::string& name : allowedNames)
    allowed.push_back(static_cast<TableOver>(std::find(overNames.begin(), overNames.end(), name) -
                                             overNames.begin()));
  const auto it = std::find(allowedNames.begin(), allowedNames.end(), t.over);
  if (it == allowedNames.end()) {
    std::string choices;
    for (std::size_t i = 0; i < allowedNames.size(); ++i)
      choices += (i ? " or " : "") + std::string("`table(") + allowedNames[i] + ")`";
    diagnostics_.report(Code::UnknownKeyword, t.overLocation,
                        "`" + p.key + "` takes " + choices + ", not `table(" + t.over + ")`" +
                            didYouMean(t.over, allowedNames));
    return std::nullopt;
  }
  over = allowed[static_cast<std::size_t>(it - allowedNames.begin())];
  const Dimension keyDimension = over == TableOver::Speed || over == TableOver::Engine
                                     ? dim::angularSpeed()
                                 : over == TableOver::Time ? dim::time()
                                                           : dim::angle();
  if (t.entries.empty()) {
    diagnostics_.report(Code::TableEmpty, p.value->location,
                        "the table of `" + p.key + "` is empty");
    return std::nullopt;
  }
  ir::Table table;
  bool ok = true;
  const std::string keyWhat = "a key of `table(" + t.over + ")`";
  const std::string valueWhat = "`" + p.key + "`";
  for (const ast::TableEntry& e : t.entries) {
    const std::optional<double> key = toSI(e.key, keyDimension, keyWhat, diagnostics_);
    const std::optional<double> value = toSI(e.value, valueDimension, valueWhat, diagnostics_);
    if (!key || !value || !checkBound(*value, valueBound, e.value, valueWhat, diagnostics_)) {
      ok = false;
      continue;
    }
    if (!table.keys.empty() && !(*key > table.keys.back())) {
      diagnostics_.report(Code::TableNotSorted, e.key.location,
                          "table keys must increase strictly; " + writtenAs(e.key) +
                              " does not follow the key before it");
      ok = false;
      continue;
    }
    table.keys.push_back(*key);
    table.values.push_back(*value);
  }
  if (!ok) return std::nullopt;
  if (over == TableOver::Angle) {
    const double period = 2 * std::numbers::pi;
    if (table.keys.front() < 0 || table.keys.back() >= period * (1 - 1e-12)) {
      diagnostics_.report(
          Code::OutOfRange, p.value->location,
          "a `table(angle)` covers one revolution: keys from 0 deg to below 360 deg");
      return std::nullopt;
    }
  }
  return table;
}

void PropertyReader::finish() {
  for (const ast::Property* p : properties_) {
    if (schema_.knows(p->key)) continue;
    diagnostics_.report(
        Code::UnknownProperty, p->keyLocation,
        owner_ + " has no property `" + p->key + "`" + didYouMean(p->key, schema_.keys()));
  }
}

}  // namespace beltc

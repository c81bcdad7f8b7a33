#include "codegen/emit.hpp"

#include <cmath>

#include "beltc/runtime/format.hpp"
#include "codegen/emitter.hpp"
#include "compiler/results.hpp"

namespace beltc {
namespace codegen {

using rt::roundTrip;

std::string literal(double value) {
  std::string text = roundTrip(value);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

namespace {
bool isControl(char c) {
  return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
}
}  // namespace

// Control characters as three-digit octal escapes, which (unlike \x) end
// where they are.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (isControl(c)) {
      const unsigned v = static_cast<unsigned char>(c);
      q += {'\\', static_cast<char>('0' + (v >> 6)), static_cast<char>('0' + ((v >> 3) & 7)),
            static_cast<char>('0' + (v & 7))};
      continue;
    }
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string commentText(const std::string& s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text;
  for (const char c : s) {
    if (!isControl(c)) {
      text += c;
      continue;
    }
    const unsigned v = static_cast<unsigned char>(c);
    text += {'\\', 'x', kHex[v >> 4], kHex[v & 15]};
  }
  return text;
}

namespace {
std::string point(const ir::Vec2& v) {
  return "{" + literal(v.x) + ", " + literal(v.y) + "}";
}

std::string orderName(double order) {
  std::string s = roundTrip(order);
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}
}  // namespace

// ------------------------------------------------------------------- names

std::string Emitter::where(const Location& l) const {
  return sourceFile_ + ":" + std::to_string(l.line);
}

const ir::Excitation* Emitter::excitation() const {
  const int e = crank().excitation;
  return e >= 0 ? &m_.excitations[static_cast<std::size_t>(e)] : nullptr;
}

const ir::Span& Emitter::span(const ir::Pulley& p, bool arriving) const {
  const int index = static_cast<int>(&p - m_.pulleys.data());
  for (const ir::Span& s : m_.spans)
    if ((arriving ? s.to : s.from) == index) return s;
  return m_.spans.front();
}

bool Emitter::moves(const ir::Span& s) const {
  return pulley(s.from).tensioner >= 0 || pulley(s.to).tensioner >= 0;
}

bool Emitter::anySpanMoves() const {
  for (const ir::Span& s : m_.spans)
    if (moves(s)) return true;
  return false;
}

std::string Emitter::spanId(const ir::Span& s) {
  const std::size_t arrow = s.name.find("->");
  return s.name.substr(0, arrow) + "__" + s.name.substr(arrow + 2);
}

// Guards: one per span, then for each tensioner its friction (2) or valve (1)
// guards, its stop guards (2), its contact and its clearance guards, as in the
// interpreter (rt::armGuardCount).
int Emitter::firstGuard(const ir::Tensioner& t) const {
  int g = static_cast<int>(m_.spans.size());
  for (const ir::Tensioner& other : m_.tensioners) {
    if (&other == &t) break;
    g += guardCount(other);
  }
  return g;
}

std::string Emitter::center(const ir::Pulley& p) const {
  return p.tensioner < 0 ? "kCenter_" + p.name : arm(armOf(p)) + ".position.center";
}

bool Emitter::anyHaltingGuard() const {
  for (const ir::Tensioner& t : m_.tensioners)
    if (!t.contacts.empty() || !t.clearances.empty()) return true;
  return false;
}

// The span's start (eq. 1) from its leaving centre and signed radius, its
// direction and length: the current ones where an end moves, the nominal
// ones between fixed centres.
std::string Emitter::clearanceArguments(const ir::Tensioner::Clearance& c) const {
  const ir::Span& s = m_.spans[static_cast<std::size_t>(c.span)];
  const std::string id = spanId(s), partials = "k.partials[" + spanIndex(s) + "]";
  return center(s.from) + ", kSignedRadius_" + pulley(s.from).name + ", " +
         (moves(s) ? partials + ".unit, " + partials + ".length"
                   : "rt::Point{kDirectionX_" + id + ", kDirectionY_" + id + "}, " +
                         spanParameters(s) + ".length") +
         ", " + center(c.pulley) + ", kRadius_" + pulley(c.pulley).name;
}

int Emitter::guardCount() const {
  int g = static_cast<int>(m_.spans.size());
  for (const ir::Tensioner& t : m_.tensioners) g += guardCount(t);
  return g;
}

// --------------------------------------------------------------- structure

std::string Emitter::run() {
  if (m_.rigOnly) return runRigsOnly();
  header();
  // The runtime header comes first: it may be precompiled.
  out_ << "#include <beltc/runtime/drive.hpp>\n\n"
       << "#include <array>\n#include <cmath>\n#include <string>\n#include <string_view>\n"
       << "#include <vector>\n\n"
       << "namespace {\n\nnamespace rt = beltc::rt;\n\n";
  constants();
  driveClass();
  out_ << "}  // namespace\n\n"
       << "int main(int argc, char** argv) { return rt::driveMain<Drive>(argc, argv, kProgram); }\n";
  return out_.str();
}

// A file of test rigs only: no drive to simulate, only the rigs' data.
std::string Emitter::runRigsOnly() {
  out_ << "// Generated by beltc " << kBeltcVersion << " from " << sourceFile_
       << " (content hash " << m_.sourceHash << ").\n"
       << "// Do not edit: change the drive file and run `beltc emit " << sourceFile_ << "`.\n"
       << "//\n"
       << "// " << m_.name << ": " << m_.rigs.size() << " tensioner test rig"
       << (m_.rigs.size() == 1 ? "" : "s") << " (paper §4, Fig. 6); all numbers are SI.\n\n"
       << "#include <beltc/runtime/drive.hpp>\n\n"
       << "#include <vector>\n\n"
       << "namespace {\n\nnamespace rt = beltc::rt;\n\n";
  programInfo();
  rigsFunction("");
  out_ << "}  // namespace\n\n"
       << "int main(int argc, char** argv) { return rt::rigMain(argc, argv, kProgram, rigs()); }\n";
  return out_.str();
}

// What the program says of itself: its drive, default output directory and
// the identity its results are resumed by.
void Emitter::programInfo() {
  out_ << "constexpr rt::ProgramInfo kProgram = {" << quoted(m_.name) << ", "
       << quoted(m_.resultsName) << ", " << quoted(m_.identity) << ", " << quoted(kBeltcVersion)
       << "};\n\n";
}

void Emitter::constants() {
  programInfo();
  const ir::Belt& b = m_.belt;
  out_ << "// Belt " << b.name << " (" << where(b.location) << ")\n"
       << "constexpr double kMassPerLength = " << literal(b.massPerLength) << ";  // kg/m\n"
       << "constexpr double kCycleAngle = " << literal(m_.cycleAngle)
       << ";  // crank rotation per engine cycle, rad\n\n";
  spanConstants();
  pulleyConstants();
  for (const ir::Tensioner& t : m_.tensioners) tensionerConstants(t);
  if (const ir::Excitation* e = excitation()) excitationConstants(*e);
  out_ << "\n";
}

void Emitter::spanConstants() {
  const ir::Belt& b = m_.belt;
  out_ << "// Spans in route order: F_0 [N], EA [N], DA [N*s], l_0 [m]; unit vectors of\n"
       << "// belt travel for the hub loads (the reference direction where an end moves).\n";
  for (const ir::Span& s : m_.spans) {
    const std::string id = spanId(s);
    out_ << "// " << s.name << " (" << where(s.location) << ")\n"
         << "constexpr rt::SpanParameters " << spanParameters(s) << " =\n    rt::spanParameters("
         << literal(b.tension) << ", " << literal(b.stiffness) << ", " << literal(b.damping) << ", "
         << literal(s.length) << ");\n";
    const rt::SpanReference reference = runtimeSpanReference(s);
    if (moves(s)) {
      out_ << "constexpr rt::SpanReference kReference_" << id << " = {" << spanParameters(s)
           << ".length, " << literal(reference.direction) << ",\n    {" << literal(reference.unit.x)
           << ", " << literal(reference.unit.y) << "}};  // nominal\n";
    } else {
      out_ << "constexpr double kDirectionX_" << id << " = " << literal(reference.unit.x) << ";\n"
           << "constexpr double kDirectionY_" << id << " = " << literal(reference.unit.y) << ";\n";
    }
  }
}

void Emitter::pulleyConstants() {
  out_ << "\n// Pulleys in declaration order.\n";
  for (const ir::Pulley& p : m_.pulleys) {
    out_ << "// " << p.name << " (" << where(p.location)
         << "): " << (p.side == ir::Side::Inner ? "inner" : "back") << " side, turns "
         << (p.rotationSense > 0 ? "counter-clockwise" : "clockwise");
    if (p.prescribed) out_ << ", driven";
    if (p.tensioner >= 0) out_ << ", on the arm of " << armOf(p).name;
    out_ << "\nconstexpr double kRadius_" << p.name << " = " << literal(p.radius) << ";  // m\n";
    // Where a span moves, eqs (1)-(3) need the signed radius and the fixed centre.
    // So do the clearance guards, at the pulley a guarded span leaves.
    bool nextToAMovingSpan = false;
    for (const ir::Span& s : m_.spans)
      if (moves(s) && (&pulley(s.from) == &p || &pulley(s.to) == &p)) nextToAMovingSpan = true;
    for (const ir::Tensioner& t : m_.tensioners)
      for (const ir::Tensioner::Clearance& c : t.clearances)
        if (&pulley(m_.spans[static_cast<std::size_t>(c.span)].from) == &p) nextToAMovingSpan = true;
    if (nextToAMovingSpan)
      out_ << "constexpr double kSignedRadius_" << p.name << " = "
           << literal(p.rotationSense * p.radius) << ";  // m, sense of rotation times radius\n";
    // Fixed centres enter where arms move: the moving spans and the check for
    // pulleys an arm would run into.
    if (p.tensioner < 0 && !m_.tensioners.empty())
      out_ << "constexpr rt::Point kCenter_" << p.name << point(p.center) << ";  // m\n";
    if (p.prescribed) continue;
    out_ << "constexpr double kInertia_" << p.name << " = " << literal(p.inertia)
         << ";  // kg*m^2\n";
    loadConstant(p);
  }
}

void Emitter::tensionerConstants(const ir::Tensioner& t) {
  const bool hydraulic = t.kind == ir::Tensioner::Kind::Hydraulic;
  const std::string& n = t.name;
  const rt::TensionerParameters parameters = runtimeTensioner(t);  // as the interpreter has them
  out_ << "\n// Tensioner " << n << " (" << where(t.location)
       << "): " << (hydraulic ? "hydraulic" : "mechanical") << ", carries " << pulley(t.pulley).name
       << "; a " << (t.intoBelt > 0 ? "counter-clockwise" : "clockwise")
       << " turn presses it into the belt\n"
       << "constexpr rt::Point kPivot_" << n << point(t.pivot) << ";  // m\n"
       << "constexpr double kArmLength_" << n << " = " << literal(t.armLength) << ";  // m\n"
       << "constexpr double kNominalAngle_" << n << " = " << literal(t.nominalAngle)
       << ";  // rad\n"
       << "constexpr rt::Direction kNominalDirection_" << n << "{"
       << literal(parameters.nominalDirection.cos) << ", "
       << literal(parameters.nominalDirection.sin) << "};  // its cos, sin\n"
       << "// arm and pulley about the pivot: J_arm + m L^2 = " << literal(t.armInertia) << " + "
       << literal(t.pulleyMass) << " L^2\n"
       << "constexpr double kInertia_" << n << " = " << literal(parameters.inertia)
       << ";  // kg*m^2\n"
       << "constexpr int kIntoBelt_" << n << " = " << t.intoBelt << ";\n";
  if (hydraulic) {
    out_ << "constexpr double kStrutAttachment_" << n << " = " << literal(t.strutAttachment)
         << ";  // m along the arm\n"
         << "constexpr rt::Point kStrutAnchor_" << n << point(t.strutAnchor) << ";  // m\n"
         << "// preload [N], rate [N/m], nominal length [m], c [N/m], d [N*s/m]\n"
         << "constexpr rt::StrutParameters kStrut_" << n << "{" << literal(parameters.strut.preload)
         << ", " << literal(parameters.strut.rate) << ", "
         << literal(parameters.strut.nominalLength) << ", "
         << literal(parameters.strut.oilStiffness) << ", " << literal(parameters.strut.oilDamping)
         << "};\n";
  } else {
    out_ << "constexpr double kSpringTorque_" << n << " = " << literal(t.springTorque)
         << ";  // N*m at the nominal angle, into the belt\n"
         << "constexpr double kSpringRate_" << n << " = " << literal(t.springRate)
         << ";  // N*m/rad\n"
         << "constexpr rt::Friction kFriction_" << n << "{" << literal(parameters.friction.loading)
         << ", " << literal(parameters.friction.unloading) << "};  // N*m loading, unloading\n";
  }
  if (t.hasStops)
    out_ << "// stops: lower and upper angle [rad], stiffness [N*m/rad], damping [N*m*s/rad^2]\n"
         << "constexpr rt::StopParameters kStops_" << n << "{" << literal(parameters.stops.min)
         << ", " << literal(parameters.stops.max) << ", " << literal(parameters.stops.stiffness)
         << ", " << literal(parameters.stops.damping) << "};\n";
}

void Emitter::driveClass() {
  const std::size_t harmonics = excitation() && excitation()->kind == ir::Excitation::Kind::Orders
                                    ? excitation()->harmonics.size()
                                    : 0;
  const bool series = excitation() && excitation()->kind == ir::Excitation::Kind::TimeSeries;
  out_ << "class Drive {\n public:\n"
       << "  static constexpr int kStateSize = " << m_.stateLayout.size() << ";\n"
       << "  static constexpr int kCoordinates = " << m_.coordinateCount << ";\n"
       << "  using State = Eigen::Matrix<double, kStateSize, 1>;\n";
  bool used[3] = {false, false, false};
  for (const ir::Analysis& a : m_.analyses) used[static_cast<int>(a.integrator)] = true;
  out_ << "  // The integrators the analyses use; only these are compiled in.\n"
       << "  static constexpr rt::IntegratorSet kIntegrators{" << (used[0] ? "true" : "false")
       << ", " << (used[1] ? "true" : "false") << ", " << (used[2] ? "true" : "false") << "};\n\n";
  out_ << "  // Pulleys in declaration order, spans in route order, tensioner arms.\n"
       << "  enum Pulley : int {\n";
  for (const ir::Pulley& p : m_.pulleys) out_ << "    " << pulleyIndex(p) << ",\n";
  out_ << "    kPulleyCount\n  };\n  enum Span : int {\n";
  for (const ir::Span& sp : m_.spans) out_ << "    " << spanIndex(sp) << ",\n";
  out_ << "    kSpanCount\n  };\n";
  if (!m_.tensioners.empty()) {
    out_ << "  enum Arm : int {\n";
    for (const ir::Tensioner& t : m_.tensioners) out_ << "    " << armIndex(t) << ",\n";
    out_ << "    kArmCount\n  };\n";
  }
  out_ << "\n  Drive() {";
  if (series)
    out_ << "\n    series_ = rt::PeriodicSpline(kSeriesCrankAngle, kSeriesDeviation, "
            "kCycleAngle);\n  ";
  out_ << "}\n\n";
  out_ << "  std::string_view name() const { return " << quoted(m_.name) << "; }\n"
       << "  int stateSize() const { return kStateSize; }\n"
       << "  int coordinateCount() const { return kCoordinates; }\n"
       << "  double cycleAngle() const { return kCycleAngle; }\n"
       << "  static const std::vector<rt::AnalysisSpec>& analyses();\n"
       << "  static const std::vector<rt::RigSpec>& rigs();\n"
       << "  const std::vector<rt::OutputColumn>& outputColumns() const;\n";
  // What each coordinate's equation balances, for the static equilibrium's messages.
  out_ << "  std::string_view coordinateName(int i) const {\n"
       << "    static constexpr std::array<std::string_view, kCoordinates> names = {\n";
  for (const std::string& name : coordinateNames(m_)) out_ << "        " << quoted(name) << ",\n";
  out_ << "    };\n    return names[static_cast<std::size_t>(i)];\n  }\n\n";
  operatingPoint(harmonics);
  rhs();
  events();
  outputs();
  energy();
  infeasibility();
  kinematics(harmonics, series);
  members(harmonics, series);
  out_ << "};\n\n"
       << "static_assert(rt::DriveModel<Drive>);\n\n";
  analysesFunction();
  rigsFunction("Drive::");
  columnsFunction();
}

void Emitter::operatingPoint(std::size_t harmonics) {
  out_ << "  void setOperatingPoint(double crankSpeed) {\n"
       << "    crankSpeed_ = crankSpeed;\n"
       << "    beltSpeed_ = kRadius_" << crank().name << " * crankSpeed;\n";
  for (const ir::Pulley& p : m_.pulleys)
    out_ << "    nominalSpeed_[" << pulleyIndex(p) << "] = beltSpeed_ / kRadius_" << p.name
         << ";\n";
  if (harmonics) {
    std::size_t i = 0;
    for (const ir::Harmonic& h : excitation()->harmonics) {
      const std::string base = "kOrder" + orderName(h.order);
      out_ << "    harmonics_[" << i++ << "] = rt::harmonic(\n        " << literal(h.order)
           << ",\n        ";
      speedDependentValue(base + "Amplitude", h.amplitude);
      out_ << ",\n        ";
      speedDependentValue(base + "Phase", h.phase);
      out_ << ");\n";
    }
  }
  out_ << "  }\n"
       << "  // Static equilibrium: mean loads, crank frozen at its position at t = 0,\n"
       << "  // no friction on the arms, check valves open.\n"
       << "  void setStaticMode(bool on) { static_ = on; }\n\n";
}

void Emitter::members(std::size_t harmonics, bool series) {
  out_ << "  double crankSpeed_ = 0, beltSpeed_ = 0;\n"
       << "  std::array<double, kPulleyCount> nominalSpeed_{};\n"
       << "  std::array<rt::SpanMode, kSpanCount> modes_{};\n";
  if (!m_.tensioners.empty())
    out_ << "  std::array<rt::ArmMode, kArmCount> armModes_{};      // mechanical arms\n"
         << "  std::array<rt::StopMode, kArmCount> stopModes_{};    // arms with end stops\n"
         << "  std::array<rt::ValveMode, kArmCount> valveModes_{};  // hydraulic struts\n";
  out_ << "  bool static_ = false;\n";
  if (anyHaltingGuard())
    out_ << "  std::string halt_;  // set by a contact or clearance guard: the run ends there\n";
  if (harmonics)
    out_ << "  std::array<rt::HarmonicCoefficients, " << harmonics << "> harmonics_{};\n";
  if (series) out_ << "  rt::PeriodicSpline series_;\n";
}

void Emitter::header() {
  out_ << "// Generated by beltc " << kBeltcVersion << " from " << sourceFile_
       << " (content hash " << m_.sourceHash << ").\n"
       << "// Do not edit: change the drive file and run `beltc emit " << sourceFile_ << "`.\n"
       << "//\n"
       << "// Drive " << m_.name << ": " << m_.pulleys.size() << " pulleys, " << m_.spans.size()
       << " spans, belt " << m_.belt.name << " ("
       << roundTrip(std::round(m_.belt.length * 1e4) / 10) << " mm), the belt circulates "
       << (m_.loopSense > 0 ? "counter-clockwise" : "clockwise") << ".\n"
       << "// Angles are deviations from the nominal rotation, positive in each pulley's\n"
       << "// sense of rotation; all numbers are SI.\n//\n"
       << "// State layout (" << m_.stateLayout.size() << " entries; the state is [q, dq/dt]):\n";
  for (const ir::StateEntry& s : m_.stateLayout) {
    std::string index = "[" + std::to_string(s.index) + "]";
    index.resize(6, ' ');
    std::string element = s.element;
    if (element.size() < 16) element.resize(16, ' ');
    std::string coordinate = s.coordinate;
    if (coordinate.size() < 15) coordinate.resize(15, ' ');
    out_ << "//   " << index << element << " " << coordinate << " " << s.unit << "\n";
  }
  out_ << "\n";
}

void Emitter::array(const std::string& name, const std::vector<double>& values, const char* unit) {
  out_ << "constexpr std::array<double, " << values.size() << "> " << name << " = {";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out_ << (i % 4 == 0 ? "\n    " : " ") << literal(values[i])
         << (i + 1 < values.size() ? "," : "");
  }
  out_ << "};  // " << unit << "\n";
}

void Emitter::loadConstant(const ir::Pulley& p) {
  const ir::LoadTorque& l = p.load;
  const char* kind = "None";
  switch (l.kind) {
    case ir::LoadTorque::Kind::None:
      kind = "None";
      break;
    case ir::LoadTorque::Kind::Constant:
      kind = "Constant";
      break;
    case ir::LoadTorque::Kind::OverTime:
      kind = "OverTime";
      break;
    case ir::LoadTorque::Kind::OverAngle:
      kind = "OverAngle";
      break;
  }
  const bool table =
      l.kind == ir::LoadTorque::Kind::OverTime || l.kind == ir::LoadTorque::Kind::OverAngle;
  if (table) {
    const char* keyUnit = l.kind == ir::LoadTorque::Kind::OverTime ? "s" : "rad";
    array("kLoadKeys_" + p.name, l.table.keys, keyUnit);
    array("kLoadValues_" + p.name, l.table.values, "N*m");
    out_ << "constexpr rt::LoadTorque kLoad_" << p.name << "{rt::LoadKind::" << kind
         << ", 0.0, kLoadKeys_" << p.name << ", kLoadValues_" << p.name << "};\n";
  } else {
    out_ << "constexpr rt::LoadTorque kLoad_" << p.name << "{rt::LoadKind::" << kind << ", "
         << literal(l.constant) << ", {}, {}};  // N*m\n";
  }
}

void Emitter::speedDependentConstant(const std::string& name, const ir::SpeedDependent& v,
                                     const char* unit) {
  if (!v.isTable) {
    out_ << "constexpr double " << name << " = " << literal(v.constant) << ";  // " << unit << "\n";
    return;
  }
  array(name + "Speeds", v.table.keys, "rad/s");
  array(name + "Values", v.table.values, unit);
}

void Emitter::excitationConstants(const ir::Excitation& e) {
  out_ << "\n// Excitation " << e.name << " (" << where(e.location) << ")\n";
  if (e.kind == ir::Excitation::Kind::Orders) {
    for (const ir::Harmonic& h : e.harmonics) {
      const std::string base = "kOrder" + orderName(h.order);
      out_ << "// order " << roundTrip(h.order) << " (" << where(h.location) << ")\n";
      speedDependentConstant(base + "Amplitude", h.amplitude, "rad");
      speedDependentConstant(base + "Phase", h.phase, "rad");
    }
    return;
  }
  const ir::TimeSeries& s = e.series;
  out_ << "// one engine cycle from " << commentText(s.file) << " (content hash " << s.fileHash
       << "): crank angle deviation over the nominal crank angle\n";
  array("kSeriesCrankAngle", s.crankAngle, "rad");
  array("kSeriesDeviation", s.deviation, "rad");
}

void Emitter::speedDependentValue(const std::string& name, const ir::SpeedDependent& v) {
  if (v.isTable)
    out_ << "rt::interpolateClamped(" << name << "Speeds, " << name << "Values, crankSpeed)";
  else
    out_ << name;
}

void Emitter::analysesFunction() {
  out_ << "const std::vector<rt::AnalysisSpec>& Drive::analyses() {\n"
       << "  static const std::vector<rt::AnalysisSpec> list = {\n";
  const std::vector<rt::AnalysisSpec> specs = runtimeAnalyses(m_);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const rt::AnalysisSpec& a = specs[i];
    const char* integrator = a.integrator == rt::IntegratorKind::DormandPrince   ? "DormandPrince"
                             : a.integrator == rt::IntegratorKind::BulirschStoer ? "BulirschStoer"
                                                                                 : "Cvode";
    out_ << "      // " << a.name << " (" << where(m_.analyses[i].location) << ")\n"
         << "      {.name = " << quoted(a.name) << ",\n       .speeds = {";
    for (std::size_t j = 0; j < a.speeds.size(); ++j)
      out_ << (j ? ", " : "") << (j && j % 4 == 0 ? "\n                   " : "")
           << literal(a.speeds[j]);
    out_ << "},  // rad/s\n"
         << "       .settle = " << literal(a.settle) << ",\n"
         << "       .settleInCycles = " << (a.settleInCycles ? "true" : "false") << ",\n"
         << "       .record = " << literal(a.record) << ",\n"
         << "       .recordInCycles = " << (a.recordInCycles ? "true" : "false") << ",\n"
         << "       .outputInterval = " << literal(a.outputInterval) << ",\n"
         << "       .integrator = rt::IntegratorKind::" << integrator << ",\n"
         << "       .relativeTolerance = " << literal(a.relativeTolerance) << ",\n"
         << "       .absoluteTolerance = " << literal(a.absoluteTolerance) << "},\n";
  }
  out_ << "  };\n  return list;\n}\n\n";
}

void Emitter::rigsFunction(const std::string& scope) {
  out_ << "const std::vector<rt::RigSpec>& " << scope << "rigs() {\n"
       << "  static const std::vector<rt::RigSpec> list = {";
  const std::vector<rt::RigSpec> specs = runtimeRigs(m_);
  const auto list = [&](const std::vector<double>& values) {
    std::string text;
    for (std::size_t j = 0; j < values.size(); ++j) text += (j ? ", " : "") + literal(values[j]);
    return text;
  };
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const rt::RigSpec& r = specs[i];
    const rt::TensionerParameters& t = r.tensioner;
    out_ << "\n      // " << r.name << " (" << where(m_.rigs[i].location) << ")\n"
         << "      {.name = " << quoted(r.name) << ",\n"
         << "       .tensioner = {.name = " << quoted(t.name) << ",\n"
         << "                     .hydraulic = " << (t.hydraulic ? "true" : "false") << ",\n"
         << "                     .pivot = {" << literal(t.pivot.x) << ", " << literal(t.pivot.y)
         << "},\n"
         << "                     .armLength = " << literal(t.armLength) << ",\n"
         << "                     .nominalAngle = " << literal(t.nominalAngle) << ",\n"
         << "                     .nominalDirection = {" << literal(t.nominalDirection.cos)
         << ", " << literal(t.nominalDirection.sin) << "},\n"
         << "                     .inertia = " << literal(t.inertia) << ",\n"
         << "                     .intoBelt = " << t.intoBelt << ",\n"
         << "                     .springTorque = " << literal(t.springTorque) << ",\n"
         << "                     .springRate = " << literal(t.springRate) << ",\n"
         << "                     .friction = {" << literal(t.friction.loading) << ", "
         << literal(t.friction.unloading) << "},\n"
         << "                     .hasStops = " << (t.hasStops ? "true" : "false") << ",\n"
         << "                     .stops = {" << literal(t.stops.min) << ", "
         << literal(t.stops.max) << ", " << literal(t.stops.stiffness) << ", "
         << literal(t.stops.damping) << "},\n"
         << "                     .strutAttachment = " << literal(t.strutAttachment) << ",\n"
         << "                     .strutAnchor = {" << literal(t.strutAnchor.x) << ", "
         << literal(t.strutAnchor.y) << "},\n"
         << "                     .strut = {" << literal(t.strut.preload) << ", "
         << literal(t.strut.rate) << ", " << literal(t.strut.nominalLength) << ", "
         << literal(t.strut.oilStiffness) << ", " << literal(t.strut.oilDamping) << "}},\n"
         << "       .direction = " << literal(r.direction) << ",  // rad\n"
         << "       .amplitudes = {" << list(r.amplitudes) << "},  // m\n"
         << "       .frequencies = {" << list(r.frequencies) << "},  // Hz\n"
         << "       .settlePeriods = " << literal(r.settlePeriods) << ",\n"
         << "       .recordPeriods = " << literal(r.recordPeriods) << ",\n"
         << "       .samplesPerPeriod = " << r.samplesPerPeriod << ",\n"
         << "       .relativeTolerance = " << literal(r.relativeTolerance) << ",\n"
         << "       .absoluteTolerance = " << literal(r.absoluteTolerance) << "},";
  }
  out_ << (specs.empty() ? "" : "\n  ") << "};\n  return list;\n}\n\n";
}

void Emitter::columnsFunction() {
  out_ << "const std::vector<rt::OutputColumn>& Drive::outputColumns() const {\n"
       << "  static const std::vector<rt::OutputColumn> columns = {\n";
  for (const rt::OutputColumn& c : outputColumns(m_)) {
    const char* statistic = "None";
    switch (c.statistic) {
      case rt::Statistic::None:
        statistic = "None";
        break;
      case rt::Statistic::MinMeanMax:
        statistic = "MinMeanMax";
        break;
      case rt::Statistic::MinMax:
        statistic = "MinMax";
        break;
      case rt::Statistic::Irregularity:
        statistic = "Irregularity";
        break;
      case rt::Statistic::MeanAmplitude:
        statistic = "MeanAmplitude";
        break;
      case rt::Statistic::Amplitude:
        statistic = "Amplitude";
        break;
      case rt::Statistic::Fraction:
        statistic = "Fraction";
        break;
    }
    out_ << "      {" << quoted(c.name) << ", " << quoted(c.unit) << ", " << literal(c.scale)
         << ", rt::Statistic::" << statistic;
    if (!c.whenZeroThroughout.empty()) out_ << ",\n       " << quoted(c.whenZeroThroughout);
    out_ << "},\n";
  }
  out_ << "  };\n  return columns;\n}\n\n";
}

}  // namespace codegen

std::string emitCpp(const ir::Model& model) {
  codegen::Emitter emitter(model);
  return emitter.run();
}

}  // namespace beltc

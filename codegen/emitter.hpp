// The code generator's internals: one Emitter per drive writes the C++ text.
// emit.cpp writes the structure (header, constants, the class, analyses and
// output columns); emit_equations.cpp the equations (kinematics, equations of
// motion, events, outputs, energy). Both follow the interpreter's evaluation
// order exactly, so that the differential tests see identical numbers.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "beltc/runtime/tensioner.hpp"
#include "compiler/ir.hpp"

namespace beltc::codegen {

// A double as a C++ literal that reads back exactly.
std::string literal(double value);
// A C++ string literal.
std::string quoted(const std::string& s);
// Text for a `//` comment: control characters (a newline in a file name would
// end the comment) as \xNN.
std::string commentText(const std::string& s);

class Emitter {
 public:
  explicit Emitter(const ir::Model& model)
      : m_(model), sourceFile_(commentText(model.sourceFile)) {}
  std::string run();

 private:
  // --- names. Identifiers made from the drive's names always carry a prefix
  // ending in `_`, and the checker rejects names with `__` or a leading or
  // trailing `_`, so that they cannot collide with each other or with fixed
  // names.
  std::string where(const Location& l) const;
  const ir::Pulley& pulley(int i) const { return m_.pulleys[static_cast<std::size_t>(i)]; }
  const ir::Pulley& crank() const { return pulley(m_.crank); }
  const ir::Tensioner& armOf(const ir::Pulley& p) const {
    return m_.tensioners[static_cast<std::size_t>(p.tensioner)];
  }
  const ir::Excitation* excitation() const;
  const ir::Span& span(const ir::Pulley& p, bool arriving) const;
  // Whether an end of the span moves with an arm.
  bool moves(const ir::Span& s) const;
  bool anySpanMoves() const;
  static std::string pulleyIndex(const ir::Pulley& p) { return "kPulley_" + p.name; }
  static std::string spanId(const ir::Span& s);
  static std::string spanIndex(const ir::Span& s) { return "kSpan_" + spanId(s); }
  static std::string spanParameters(const ir::Span& s) { return "kParameters_" + spanId(s); }
  static std::string armIndex(const ir::Tensioner& t) { return "kArm_" + t.name; }
  // The local name of `k.arms[kArm_T]` (see armAliases).
  static std::string arm(const ir::Tensioner& t) { return "arm_" + t.name; }
  std::string stateIndex(int coordinate, bool rate) const {
    return std::to_string(rate ? m_.coordinateCount + coordinate : coordinate);
  }
  std::string stateIndex(const ir::Pulley& p, bool rate) const { return stateIndex(p.coordinate, rate); }
  int firstGuard(const ir::Tensioner& t) const;
  static int guardCount(const ir::Tensioner& t) {
    return rt::armGuardCount(t.kind == ir::Tensioner::Kind::Hydraulic, t.hasStops,
                             static_cast<int>(t.contacts.size()),
                             static_cast<int>(t.clearances.size()));
  }
  // The centre of a pulley as the kinematics have it (fixed or on an arm).
  std::string center(const ir::Pulley& p) const;
  std::string center(int p) const { return center(pulley(p)); }
  int guardCount() const;
  // Whether any guard ends the simulation (contacts and clearances).
  bool anyHaltingGuard() const;
  // The arguments of rt::clearanceGuard for a span and a pulley.
  std::string clearanceArguments(const ir::Tensioner::Clearance& c) const;

  // --- structure (emit.cpp)
  void header();
  void array(const std::string& name, const std::vector<double>& values, const char* unit);
  void programInfo();
  void constants();
  void spanConstants();
  void pulleyConstants();
  void loadConstant(const ir::Pulley& p);
  void tensionerConstants(const ir::Tensioner& t);
  void speedDependentConstant(const std::string& name, const ir::SpeedDependent& v, const char* unit);
  void excitationConstants(const ir::Excitation& e);
  void speedDependentValue(const std::string& name, const ir::SpeedDependent& v);
  void driveClass();
  void operatingPoint(std::size_t harmonics);
  void members(std::size_t harmonics, bool series);
  void analysesFunction();
  void rigsFunction(const std::string& scope);
  std::string runRigsOnly();
  void columnsFunction();

  // --- equations (emit_equations.cpp)
  void rhs();
  void armEquation(const ir::Tensioner& t);
  void events();
  void guardsFunction();
  void guardNameFunction();
  void switchModesFunction();
  void resetModesFunction();
  void outputs();
  void energy();
  void infeasibility();
  void kinematics(std::size_t harmonics, bool series);
  void spanKinematics(const ir::Span& s);
  void armTorques(const ir::Tensioner& t);
  // `const rt::ArmState& arm_T = k.arms[kArm_T];` for every tensioner.
  void armAliases(bool writable = false);
  std::string centerVelocityTerm(const ir::Span& s, bool leaving) const;

  const ir::Model& m_;
  const std::string sourceFile_;  // the drive file's name, for comments
  std::ostringstream out_;
};

}  // namespace beltc::codegen

// The C++ printer of the equation IR (compiler/equations.hpp): the drive's
// constants and its model class, every slot by name, expressions as nested
// runtime calls laid out within 100 columns. It knows no element: the
// program says what is computed, the kernel table how a call is written.
#pragma once

#include <functional>
#include <string>

#include "codegen/cpp_writer.hpp"
#include "compiler/equations.hpp"

namespace beltc::codegen {

// The state's layout in words: "[q, dq/dt] of its N coordinates", then what
// the first-order states beyond them are (their slots' descriptions).
std::string stateLayout(const eq::Program& program);

class ProgramPrinter {
 public:
  explicit ProgramPrinter(const eq::Program& program) : p_(program) {}

  // The drive's constants, at namespace scope.
  void constants(CppWriter& w);
  // The model class `Drive` from its enumerations to its members, given the
  // lines of its interface that are not equations (sizes, analyses, ...).
  void driveClass(CppWriter& w, const std::function<void(CppWriter&)>& interface);

 private:
  // How a slot is named where it is read.
  std::string name(eq::SlotId slot) const;
  // An expression on one line, and its precedence (higher binds tighter).
  std::string flat(eq::NodeId node) const;
  int precedence(eq::NodeId node) const;
  // An expression laid out from column `column` on, broken at its calls'
  // arguments where it would pass column 100 (less `reserve`).
  std::string laidOut(eq::NodeId node, int column, int reserve) const;
  std::string operand(eq::NodeId node, int minimum) const;
  // `target = value;` and the like, with the statement's comment above it.
  void statement(CppWriter& w, const eq::Statement& s, bool& inScope) const;
  void block(CppWriter& w, const eq::Block& block) const;
  void assignment(CppWriter& w, const std::string& target, const char* op, eq::NodeId value) const;
  std::string typeName(eq::Type type, std::size_t size) const;
  std::string listSize(eq::SlotId slot) const;

  const eq::Program& p_;
  mutable int indent_ = 0;  // of the line an expression is laid out on
};

}  // namespace beltc::codegen

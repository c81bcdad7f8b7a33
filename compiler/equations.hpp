// The equation IR: the model's functions as data (architecture.md, "Equations
// live once"). Lowering builds it from the model IR, each element kind
// contributing its part (compiler/elements/); the C++ printer
// (codegen/print_cpp.cpp) prints it and the interpreter
// (interpreter/evaluator.cpp) evaluates it, and neither knows an element.
//
// A program is a set of typed, named slots (constants, operating-point
// parameters, the state, discrete modes, kinematic quantities and locals) and
// blocks of statements over them. Expressions are trees of runtime kernel
// calls (compiler/kernels.hpp) over slots and literals; the order of the
// statements and the shape of the trees are the order and the shape of the
// floating-point operations, in both back ends alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "beltc/runtime/model.hpp"
#include "compiler/kernels.hpp"
#include "compiler/source.hpp"

namespace beltc::eq {

// Where a slot's value lives and who writes it.
enum class Storage : std::uint8_t {
  Constant,   // fixed for the drive (constexpr in the generated code)
  Parameter,  // set per operating point (setOperatingPoint, setStaticMode)
  Time,       // t
  State,      // y[index]: read by every function, written by mode switches
  Mode,       // a discrete state: written by mode switches and resets
  Kinematic,  // computed by the kinematics block, read by the functions
  Local,      // computed and read within one block
};

using SlotId = int;
using NodeId = int;

struct Slot {
  std::string name;  // an identifier, stable under edits of the drive: "u_Alternator"
  Type type = Type::Real;
  Storage storage = Storage::Local;
  int stateIndex = -1;  // State: the index in y
  std::string unit;     // of a Real, for the reader ("rad/s")
  std::string comment;  // what it is
  Location source;      // the element it belongs to
};

// An expression node: a literal, a slot, a kernel call, or a selection that
// evaluates only the branch it takes (`static ? a : b`).
struct Node {
  enum class Kind : std::uint8_t { Literal, Slot, Call, Select, List } kind = Kind::Literal;
  Type type = Type::Real;
  double number = 0;  // Literal of a Real, Integer, Flag or mode
  std::string text;   // Literal of a Text
  SlotId slot = -1;
  Kernel kernel = Kernel::Count;
  std::vector<NodeId> args;  // Call: the operands; Select: condition, then, else; List: items
};

// A statement of a block.
struct Statement {
  enum class Kind : std::uint8_t {
    Set,          // target = value (a Local or Kinematic is defined here)
    Accumulate,   // target += value
    Derivative,   // dy[state index of target] = value
    Compute,      // evaluate the kinematics block here (from here on `k` is fresh)
    ReturnIfAny,  // return value (a Text) if it is not empty
    Output        // out[target] = value (target: the column's index)
  } kind = Kind::Set;
  SlotId target = -1;
  NodeId value = -1;
  std::string comment;  // printed above the statement
  Location source;
};

struct Block {
  std::vector<Statement> statements;
  SlotId result = -1;  // the slot a value-returning block returns (energy, power)
};

// An event guard (>= 0 while the mode holds) and what happens when it fires.
struct Guard {
  std::string name;  // stable identifier: "Crank__Alt_Slack"
  NodeId value = -1;
  NodeId label = -1;   // a Text: what the guard is, in messages ("span X going slack")
  Block onSwitch;      // the mode switch (and reset of states) when it fires
  bool halts = false;  // sets the halt reason: the simulation ends there
  Location source;
};

struct Program {
  std::string name;  // the drive's
  std::vector<Slot> slots;
  std::vector<Node> nodes;

  Block constants;       // Set of every Constant slot, in order
  Block operatingPoint;  // Set of the Parameters from crankSpeed (a Parameter slot)
  Block kinematics;      // Set of the Kinematic slots
  Block rhs;             // Derivative of every state
  std::vector<Guard> guards;
  Block afterSwitch;                      // after the switches of the guards that fired
  Block reset;                            // the modes from the state (at a start)
  std::vector<rt::OutputColumn> columns;  // the outputs' order, decided here once
  std::vector<std::string> outputNames;   // an identifier per column: "kOutput_Crank_speed"
  Block outputs;                          // an Output statement per column
  Block energy, dissipation;              // each returns its result slot
  Block infeasibility;                    // ReturnIfAny statements

  // Special slots: time, the parameters, the halt reason, and where the drive
  // file declares each element (a SourceTable constant).
  SlotId time = -1, crankSpeed = -1, staticMode = -1, halt = -1, sources = -1;
  // Set by setUniformCrank (an analysis with `excitation = none`): the crank
  // turns uniformly; -1 where no analysis asks for it.
  SlotId uniformCrank = -1;
  int stateSize = 0, coordinateCount = 0;
  std::vector<std::string> coordinateNames;  // what each coordinate's equation balances
  std::vector<int> coordinateSources;        // and its element's entry in `sources`
  std::vector<int> guardSources;             // each guard's element's entry in `sources` (-1: none)

  const Slot& slot(SlotId s) const { return slots[static_cast<std::size_t>(s)]; }
  const Node& node(NodeId n) const { return nodes[static_cast<std::size_t>(n)]; }
};

// `beltc ir --equations`: the program as text, a line per statement.
std::string print(const Program& program);

}  // namespace beltc::eq

// Building the equation IR (equations.hpp): slots, nodes and statements, with
// every kernel call checked against the kernel's operand types. The elements
// (compiler/elements/*.cpp) contribute their parts through it.
#pragma once

#include <initializer_list>
#include <string>

#include "compiler/equations.hpp"
#include "compiler/ir.hpp"

namespace beltc::eq {

class Builder {
 public:
  explicit Builder(Program& program) : p_(program) {}

  SlotId slot(std::string name, Type type, Storage storage, std::string unit = {},
              std::string comment = {}, Location source = {});
  // A Constant slot set to `value` in the constants block.
  SlotId constant(std::string name, NodeId value, std::string unit = {}, std::string comment = {},
                  Location source = {});
  SlotId constant(std::string name, double value, std::string unit = {}, std::string comment = {},
                  Location source = {});
  // A State slot: y[index].
  SlotId state(std::string name, int index, std::string unit, std::string comment, Location source);

  NodeId number(double value, Type type = Type::Real);
  NodeId text(std::string value);
  NodeId ref(SlotId slot);
  NodeId call(Kernel kernel, std::initializer_list<NodeId> args);
  NodeId select(NodeId condition, NodeId then, NodeId otherwise);
  NodeId list(Type type, std::vector<NodeId> items);

  void set(Block& block, SlotId target, NodeId value, std::string comment = {},
           Location source = {});
  void accumulate(Block& block, SlotId target, NodeId value);
  void derivative(Block& block, SlotId state, NodeId value, std::string comment = {},
                  Location source = {});
  void compute(Block& block);
  void returnIfAny(Block& block, NodeId value);
  // The next output column and its value.
  void output(Block& block, rt::OutputColumn column, NodeId value);

  // A slot of `storage` set to `value` in `block`.
  SlotId defined(std::string name, NodeId value, Storage storage, Block& block,
                 std::string unit = {}, std::string comment = {}, Location source = {});
  // A value-returning block's sum, after a fresh kinematics: a Local set to
  // 0, the block's result, which Accumulate statements add to.
  SlotId sum(Block& block, std::string name, std::string unit);
  // A Kinematic slot set in the kinematics block.
  SlotId kinematic(std::string name, NodeId value, std::string unit = {}, std::string comment = {},
                   Location source = {});

  Type typeOf(NodeId n) const { return p_.node(n).type; }
  Program& program() { return p_; }

 private:
  Program& p_;
};

// The whole program of a drive (not of a file of rigs only).
Program buildEquations(const ir::Model& model);

}  // namespace beltc::eq

#include "compiler/equation_builder.hpp"

#include <stdexcept>

namespace beltc::eq {

namespace {
const char* typeName(Type t) {
  switch (t) {
#define BELTC_EQ_TYPE_NAME(id, storage, spelling) \
  case Type::id:                                  \
    return #id;
    BELTC_EQ_TYPES(BELTC_EQ_TYPE_NAME)
#undef BELTC_EQ_TYPE_NAME
  }
  return "?";
}
}  // namespace

SlotId Builder::slot(std::string name, Type type, Storage storage, std::string unit,
                     std::string comment, Location source) {
  Slot s;
  s.name = std::move(name);
  s.type = type;
  s.storage = storage;
  s.unit = std::move(unit);
  s.comment = std::move(comment);
  s.source = source;
  p_.slots.push_back(std::move(s));
  return static_cast<SlotId>(p_.slots.size()) - 1;
}

SlotId Builder::defined(std::string name, NodeId value, Storage storage, Block& block,
                        std::string unit, std::string comment, Location source) {
  const SlotId s =
      slot(std::move(name), typeOf(value), storage, std::move(unit), std::move(comment), source);
  set(block, s, value);
  return s;
}

SlotId Builder::constant(std::string name, NodeId value, std::string unit, std::string comment,
                         Location source) {
  return defined(std::move(name), value, Storage::Constant, p_.constants, std::move(unit),
                 std::move(comment), source);
}

SlotId Builder::constant(std::string name, double value, std::string unit, std::string comment,
                         Location source) {
  return constant(std::move(name), number(value), std::move(unit), std::move(comment), source);
}

SlotId Builder::state(std::string name, int index, std::string unit, std::string comment,
                      Location source) {
  const SlotId s = slot(std::move(name), Type::Real, Storage::State, std::move(unit),
                        std::move(comment), source);
  p_.slots[static_cast<std::size_t>(s)].stateIndex = index;
  return s;
}

NodeId Builder::number(double value, Type type) {
  Node n;
  n.kind = Node::Kind::Literal;
  n.type = type;
  n.number = value;
  p_.nodes.push_back(std::move(n));
  return static_cast<NodeId>(p_.nodes.size()) - 1;
}

NodeId Builder::text(std::string value) {
  Node n;
  n.kind = Node::Kind::Literal;
  n.type = Type::Text;
  n.text = std::move(value);
  p_.nodes.push_back(std::move(n));
  return static_cast<NodeId>(p_.nodes.size()) - 1;
}

NodeId Builder::ref(SlotId slot) {
  Node n;
  n.kind = Node::Kind::Slot;
  n.type = p_.slot(slot).type;
  n.slot = slot;
  p_.nodes.push_back(std::move(n));
  return static_cast<NodeId>(p_.nodes.size()) - 1;
}

// The operands' types are the kernel's: a mistake here is beltc's, found by
// every test that lowers a drive.
NodeId Builder::call(Kernel kernel, std::initializer_list<NodeId> args) {
  const KernelInfo& k = info(kernel);
  if (static_cast<int>(args.size()) != k.arity)
    throw std::logic_error(std::string("equation IR: ") + k.name + " takes " +
                           std::to_string(k.arity) + " operands, not " +
                           std::to_string(args.size()));
  int i = 0;
  for (const NodeId a : args) {
    if (typeOf(a) != k.operands[static_cast<std::size_t>(i)])
      throw std::logic_error(std::string("equation IR: operand ") + std::to_string(i) + " of " +
                             k.name + " is a " + typeName(typeOf(a)) + ", not a " +
                             typeName(k.operands[static_cast<std::size_t>(i)]));
    ++i;
  }
  Node n;
  n.kind = Node::Kind::Call;
  n.type = k.result;
  n.kernel = kernel;
  n.args = args;
  p_.nodes.push_back(std::move(n));
  return static_cast<NodeId>(p_.nodes.size()) - 1;
}

NodeId Builder::select(NodeId condition, NodeId then, NodeId otherwise) {
  if (typeOf(condition) != Type::Flag || typeOf(then) != typeOf(otherwise))
    throw std::logic_error("equation IR: a selection needs a flag and two values of one type");
  Node n;
  n.kind = Node::Kind::Select;
  n.type = typeOf(then);
  n.args = {condition, then, otherwise};
  p_.nodes.push_back(std::move(n));
  return static_cast<NodeId>(p_.nodes.size()) - 1;
}

NodeId Builder::list(Type type, std::vector<NodeId> items) {
  Node n;
  n.kind = Node::Kind::List;
  n.type = type;
  n.args = std::move(items);
  p_.nodes.push_back(std::move(n));
  return static_cast<NodeId>(p_.nodes.size()) - 1;
}

void Builder::set(Block& block, SlotId target, NodeId value, std::string comment, Location source) {
  if (p_.slot(target).type != typeOf(value))
    throw std::logic_error("equation IR: " + p_.slot(target).name + " is a " +
                           typeName(p_.slot(target).type) + ", set to a " +
                           typeName(typeOf(value)));
  block.statements.push_back({Statement::Kind::Set, target, value, std::move(comment), source});
}

void Builder::accumulate(Block& block, SlotId target, NodeId value) {
  block.statements.push_back({Statement::Kind::Accumulate, target, value, {}, {}});
}

void Builder::derivative(Block& block, SlotId state, NodeId value, std::string comment,
                         Location source) {
  block.statements.push_back(
      {Statement::Kind::Derivative, state, value, std::move(comment), source});
}

void Builder::compute(Block& block) {
  block.statements.push_back({Statement::Kind::Compute, -1, -1, {}, {}});
}

void Builder::returnIfAny(Block& block, NodeId value) {
  block.statements.push_back({Statement::Kind::ReturnIfAny, -1, value, {}, {}});
}

void Builder::output(Block& block, rt::OutputColumn column, NodeId value) {
  if (typeOf(value) != Type::Real) throw std::logic_error("equation IR: an output is a Real");
  block.statements.push_back(
      {Statement::Kind::Output, static_cast<int>(p_.columns.size()), value, {}, {}});
  // "Crank->Alt.force" as an identifier: "kOutput_Crank__Alt_force".
  std::string name = "kOutput_";
  for (std::size_t i = 0; i < column.name.size(); ++i) {
    if (column.name.compare(i, 2, "->") == 0) {
      name += "__";
      ++i;
    } else {
      name += column.name[i] == '.' ? '_' : column.name[i];
    }
  }
  p_.outputNames.push_back(std::move(name));
  p_.columns.push_back(std::move(column));
}

SlotId Builder::kinematic(std::string name, NodeId value, std::string unit, std::string comment,
                          Location source) {
  return defined(std::move(name), value, Storage::Kinematic, p_.kinematics, std::move(unit),
                 std::move(comment), source);
}

SlotId Builder::sum(Block& block, std::string name, std::string unit) {
  compute(block);
  const SlotId s = defined(std::move(name), number(0.0), Storage::Local, block, std::move(unit));
  block.result = s;
  return s;
}

}  // namespace beltc::eq

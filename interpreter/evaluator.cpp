#include "interpreter/evaluator.hpp"

#include <cstring>
#include <stdexcept>
#include <utility>

#include "beltc/runtime/format.hpp"

namespace beltc::interp {

namespace {

namespace ops = eq::ops;  // as the kernel table names them

// A structure of reals on rt::Dual and the same on double: the values and
// the derivatives interleaved, the values alone (for the conversions
// between them, which the kernels written for double need).
template <class X>
struct OnDouble {
  using type = X;
};
template <>
struct OnDouble<rt::Dual> {
  using type = double;
};
template <template <class> class B>
struct OnDouble<B<rt::Dual>> {
  using type = B<double>;
};
template <class X>
using OnDoubleOf = typename OnDouble<std::remove_cvref_t<X>>::type;

// Its values; `varying` is set if any of them has a derivative.
template <class X>
OnDoubleOf<X> valuesOf(const X& x, bool& varying) {
  using P = OnDoubleOf<X>;
  static_assert(sizeof(X) == 2 * sizeof(P) && std::is_trivially_copyable_v<X>);
  double both[sizeof(X) / sizeof(double)];
  std::memcpy(both, &x, sizeof(X));
  double values[sizeof(P) / sizeof(double)];
  for (std::size_t i = 0; i < std::size(values); ++i) {
    values[i] = both[2 * i];
    varying = varying || both[2 * i + 1] != 0;
  }
  P p;
  std::memcpy(&p, values, sizeof(P));
  return p;
}

// A value on double as a constant on rt::Dual (no derivative).
template <class X>
X constantOf(const OnDoubleOf<X>& p) {
  using P = OnDoubleOf<X>;
  double values[sizeof(P) / sizeof(double)];
  std::memcpy(values, &p, sizeof(P));
  double both[sizeof(X) / sizeof(double)] = {};
  for (std::size_t i = 0; i < std::size(values); ++i) both[2 * i] = values[i];
  X x;
  std::memcpy(&x, both, sizeof(X));
  return x;
}

// Where a kernel's operand or result of type A is kept on S.
template <class S, class A>
using StoredOn = OnScalar<S, StorageOf<OnDoubleOf<A>>>;

// An operand as the kernel takes it: as stored, or (a kernel for double on
// a value on rt::Dual) its values.
template <class A, class Stored>
decltype(auto) operandAs(const Stored& x, bool& varying) {
  if constexpr (std::is_same_v<std::remove_cvref_t<A>, Stored> ||
                std::is_same_v<OnDoubleOf<Stored>, Stored>)
    return (x);
  else
    return valuesOf(x, varying);
}

// A kernel's call on the frame: its operands from their arenas, its result
// into its own.
template <class S, eq::Kernel K, auto F, class R, class... A, std::size_t... I>
void invoke(R (*)(A...), BasicFrame<S>& f, const BasicInstruction<S>& ins,
            std::index_sequence<I...>) {
  const int* operands = f.operands(ins.first);
  if constexpr (std::is_same_v<S, double>) {
    f.template at<StorageOf<R>>(ins.result) = F(f.template at<StorageOf<A>>(operands[I])...);
  } else {
    bool varying = false;
    using Result = StoredOn<S, R>;
    using Plain = std::remove_cvref_t<R>;
    const auto result = F(operandAs<A>(f.template at<StoredOn<S, A>>(operands[I]), varying)...);
    // An operand's derivative went into a part of the kernel written for
    // double (a parameter typed double, or a result that keeps no
    // derivative): only a discrete result (a mode, a flag, a text) may take
    // it.
    constexpr bool discrete = std::is_same_v<Plain, bool> || std::is_integral_v<Plain> ||
                              std::is_enum_v<Plain> || std::is_same_v<Plain, std::string>;
    if (varying && !discrete)
      throw std::logic_error(std::string("the derivative of the equations reaches kernel ") +
                             eq::info(K).name + ", which is written for double there");
    if constexpr (std::is_same_v<Plain, Result> || std::is_same_v<OnDoubleOf<Result>, Result>)
      f.template at<Result>(ins.result) = result;
    else
      f.template at<Result>(ins.result) = constantOf<Result>(result);
  }
}

template <class R, class... A>
constexpr std::size_t arity(R (*)(A...)) {
  return sizeof...(A);
}

template <class S, eq::Kernel K, auto F>
void runKernel(BasicFrame<S>& f, const BasicInstruction<S>& ins) {
  invoke<S, K, F>(F, f, ins, std::make_index_sequence<arity(F)>{});
}

// Where a member accessor (a kernel of the Member form: a structure of
// doubles in, a member out) finds its member, in bytes: read off the
// accessor by calling it on a structure whose doubles count up.
template <class R, class A>
std::size_t offsetOf(R (*accessor)(A)) {
  using S = std::remove_cvref_t<A>;
  if constexpr (std::is_class_v<S> && std::is_trivially_copyable_v<S> &&
                sizeof(S) % sizeof(double) == 0 && std::is_trivially_copyable_v<R> &&
                sizeof(R) % sizeof(double) == 0) {
    double counting[sizeof(S) / sizeof(double)];
    for (std::size_t i = 0; i < std::size(counting); ++i) counting[i] = static_cast<double>(i);
    S s;
    std::memcpy(&s, counting, sizeof(S));
    const R member = accessor(s);
    double first;
    std::memcpy(&first, &member, sizeof(double));
    return static_cast<std::size_t>(first) * sizeof(double);
  } else {
    return 0;  // not a member of a structure of doubles
  }
}
template <class R, class... A>
std::size_t offsetOf(R (*)(A...)) {
  return 0;  // not a member accessor
}

template <auto F>
std::size_t memberOffset() {
  return offsetOf(F);
}

// (On double: the Field instructions are the double evaluator's.)
template <class T>
constexpr std::array<std::size_t (*)(), static_cast<std::size_t>(eq::Kernel::Count)>
memberOffsets() {
  return {
#define BELTC_EQ_KERNEL_OFFSET(id, function, form, text) &memberOffset<&function>,
      BELTC_EQ_KERNELS(BELTC_EQ_KERNEL_OFFSET)
#undef BELTC_EQ_KERNEL_OFFSET
  };
}
constexpr auto kMemberOffsets = memberOffsets<double>();

std::size_t sizeOf(eq::Type type) {
  switch (type) {
#define BELTC_EQ_SIZE(id, storage, spelling) \
  case eq::Type::id:                         \
    return sizeof(storage);
    BELTC_EQ_TYPES(BELTC_EQ_SIZE)
#undef BELTC_EQ_SIZE
  }
  return 0;
}

// The kernels on the scalar type T (kernels.hpp).
template <class T>
constexpr std::array<void (*)(BasicFrame<T>&, const BasicInstruction<T>&),
                     static_cast<std::size_t>(eq::Kernel::Count)>
runners() {
  return {
#define BELTC_EQ_KERNEL_RUNNER(id, function, form, text) &runKernel<T, eq::Kernel::id, &function>,
      BELTC_EQ_KERNELS(BELTC_EQ_KERNEL_RUNNER)
#undef BELTC_EQ_KERNEL_RUNNER
  };
}
template <class S>
constexpr auto kRunners = runners<S>();

template <class S, class T>
void copyValue(BasicFrame<S>& f, const BasicInstruction<S>& ins) {
  f.template at<T>(ins.result) = f.template at<T>(f.operands(ins.first)[0]);
}

// A list's items (operand 0: how many) into the list; its capacity stays.
// A list kept on S (OnScalar: its items depend on the state) takes them as
// they are; the others are of constants: on rt::Dual an item with a
// derivative is an error.
template <class S, class T>
void buildList(BasicFrame<S>& f, const BasicInstruction<S>& ins) {
  const int* operands = f.operands(ins.first);
  using List = OnScalar<S, std::vector<T>>;
  List& list = f.template at<List>(ins.result);
  list.clear();
  for (int i = 1; i <= operands[0]; ++i) {
    const OnScalar<S, T>& item = f.template at<OnScalar<S, T>>(operands[i]);
    if constexpr (std::is_same_v<typename List::value_type, OnScalar<S, T>>) {
      list.push_back(item);
    } else {
      bool varying = false;
      list.push_back(operandAs<T>(item, varying));
      if (varying) throw std::logic_error("the derivative of the equations reaches a list");
    }
  }
}

// Whether a stored type is a list (std::vector) of items.
template <class T>
struct ListItem {
  using type = void;
};
template <class T>
struct ListItem<std::vector<T>> {
  using type = T;
};

// A literal into its slot: a number, a flag, a text, or an enumerator of a
// mode or kind by its value.
template <class S, class T>
void setLiteral(BasicFrame<S>& f, int index, const eq::Node& n) {
  if constexpr (std::is_same_v<T, std::string>)
    f.template at<T>(index) = n.text;
  else if constexpr (std::is_same_v<T, bool>)
    f.template at<T>(index) = n.number != 0;
  else if constexpr (std::is_arithmetic_v<T>)
    f.template at<T>(index) = static_cast<T>(n.number);
  else if constexpr (std::is_same_v<T, rt::Dual>)
    f.template at<T>(index) = rt::Dual(n.number);
  else if constexpr (std::is_enum_v<T>)
    f.template at<T>(index) = static_cast<T>(static_cast<std::underlying_type_t<T>>(n.number));
  else
    throw std::logic_error("equation IR: no literal of this type");
}

}  // namespace

template <class S>
char* BasicFrame<S>::address(eq::Type type, int index) {
  switch (type) {
#define BELTC_EQ_ADDRESS(id, storage, spelling) \
  case eq::Type::id:                            \
    return reinterpret_cast<char*>(&at<OnScalar<S, storage>>(index));
    BELTC_EQ_TYPES(BELTC_EQ_ADDRESS)
#undef BELTC_EQ_ADDRESS
  }
  return nullptr;
}

template <class S>
int BasicEvaluator<S>::allocate(eq::Type type) {
  switch (type) {
#define BELTC_EQ_ALLOCATE(id, storage, spelling) \
  case eq::Type::id:                             \
    return frame_.template allocate<OnScalar<S, storage>>();
    BELTC_EQ_TYPES(BELTC_EQ_ALLOCATE)
#undef BELTC_EQ_ALLOCATE
  }
  throw std::logic_error("equation IR: a value of no type");
}

template <class S>
void BasicEvaluator<S>::emitCopy(eq::Type type, int from, int to, Tape& tape) {
  if (from == to) return;  // the same storage (an alias)
  Instruction ins;
  ins.result = to;
  ins.first = static_cast<int>(frame_.operandList().size());
  frame_.operandList().push_back(from);
  switch (type) {
#define BELTC_EQ_COPY(id, storage, spelling)       \
  case eq::Type::id:                               \
    ins.run = &copyValue<S, OnScalar<S, storage>>; \
    break;
    BELTC_EQ_TYPES(BELTC_EQ_COPY)
#undef BELTC_EQ_COPY
  }
  tape.code.push_back(ins);
}

template <class S>
int BasicEvaluator<S>::literalIndex(const eq::Node& n) {
  const auto key = std::make_pair(static_cast<int>(n.type),
                                  n.type == eq::Type::Text ? n.text : rt::roundTrip(n.number));
  if (const auto found = literals_.find(key); found != literals_.end()) return found->second;
  const int index = allocate(n.type);
  literals_.emplace(key, index);
  switch (n.type) {
#define BELTC_EQ_LITERAL(id, storage, spelling)            \
  case eq::Type::id:                                       \
    setLiteral<S, OnScalar<S, storage>>(frame_, index, n); \
    break;
    BELTC_EQ_TYPES(BELTC_EQ_LITERAL)
#undef BELTC_EQ_LITERAL
  }
  return index;
}

template <class S>
int BasicEvaluator<S>::compile(eq::NodeId id, Tape& tape, int destination) {
  const eq::Node& n = program_.node(id);
  switch (n.kind) {
    case eq::Node::Kind::Literal: {
      const int index = literalIndex(n);
      if (destination >= 0) emitCopy(n.type, index, destination, tape);
      return destination >= 0 ? destination : index;
    }
    case eq::Node::Kind::Slot: {
      const int index = slotIndex(n.slot);
      if (destination >= 0) emitCopy(n.type, index, destination, tape);
      return destination >= 0 ? destination : index;
    }
    case eq::Node::Kind::Call: {
      std::vector<int> key = {static_cast<int>(n.kernel)};
      for (const eq::NodeId a : n.args) key.push_back(compile(a, tape));
      // The same kernel on the same values: computed once.
      if (const auto found = computed_.find(key); found != computed_.end()) {
        if (destination >= 0) emitCopy(n.type, found->second, destination, tape);
        return destination >= 0 ? destination : found->second;
      }
      Instruction ins;
      ins.result = destination >= 0 ? destination : allocate(n.type);
      // (On rt::Dual a member is a call, on the structure's derivatives too.)
      if (eq::info(n.kernel).form == eq::Form::Member && std::is_same_v<S, double>) {
        ins.op = Instruction::Op::Field;
        ins.structure = program_.node(n.args[0]).type;
        ins.type = n.type;
        ins.a = key[1];
        ins.b = static_cast<int>(kMemberOffsets[static_cast<std::size_t>(n.kernel)]());
        ins.size = sizeOf(n.type);
        tape.code.push_back(ins);
        computed_.emplace(std::move(key), ins.result);
        return ins.result;
      }
      switch (n.kernel) {
        case eq::Kernel::Add:
          ins.op = Instruction::Op::Add;
          break;
        case eq::Kernel::Subtract:
          ins.op = Instruction::Op::Subtract;
          break;
        case eq::Kernel::Multiply:
          ins.op = Instruction::Op::Multiply;
          break;
        case eq::Kernel::Divide:
          ins.op = Instruction::Op::Divide;
          break;
        default:
          ins.run = kRunners<S>[static_cast<std::size_t>(n.kernel)];
          ins.first = static_cast<int>(frame_.operandList().size());
          for (std::size_t i = 1; i < key.size(); ++i) frame_.operandList().push_back(key[i]);
      }
      if (ins.op != Instruction::Op::Call) {
        ins.a = key[1];
        ins.b = key[2];
      }
      tape.code.push_back(ins);
      computed_.emplace(std::move(key), ins.result);
      return ins.result;
    }
    case eq::Node::Kind::Select: {
      // On the static flag: the tape's variant knows its value.
      const eq::Node& flag = program_.node(n.args[0]);
      if (flag.kind == eq::Node::Kind::Slot && flag.slot == program_.staticMode)
        return compile(n.args[compilingStatic_ ? 1 : 2], tape, destination);
      // Only the branch taken is evaluated, as in C++.
      const int result = destination >= 0 ? destination : allocate(n.type);
      const int condition = compile(n.args[0], tape);
      Instruction test;
      test.op = Instruction::Op::JumpUnless;
      test.result = condition;
      const std::size_t testAt = tape.code.size();
      tape.code.push_back(test);
      // What a branch computes is not there after it: nothing in it is reused.
      const auto before = computed_;
      compile(n.args[1], tape, result);
      computed_ = before;
      Instruction jump;
      jump.op = Instruction::Op::Jump;
      const std::size_t jumpAt = tape.code.size();
      tape.code.push_back(jump);
      tape.code[testAt].target = static_cast<int>(tape.code.size());
      compile(n.args[2], tape, result);
      computed_ = before;
      tape.code[jumpAt].target = static_cast<int>(tape.code.size());
      return result;
    }
    case eq::Node::Kind::List: {
      std::vector<int> items;
      for (const eq::NodeId a : n.args) items.push_back(compile(a, tape));
      Instruction ins;
      ins.result = destination >= 0 ? destination : allocate(n.type);
      ins.first = static_cast<int>(frame_.operandList().size());
      frame_.operandList().push_back(static_cast<int>(items.size()));
      for (const int i : items) frame_.operandList().push_back(i);
      switch (n.type) {
#define BELTC_EQ_LIST(id, storage, spelling)                         \
  case eq::Type::id:                                                 \
    if constexpr (!std::is_void_v<typename ListItem<storage>::type>) \
      ins.run = &buildList<S, typename ListItem<storage>::type>;     \
    else                                                             \
      throw std::logic_error("equation IR: no list of this type");   \
    break;
        BELTC_EQ_TYPES(BELTC_EQ_LIST)
#undef BELTC_EQ_LIST
      }
      tape.code.push_back(ins);
      return ins.result;
    }
  }
  throw std::logic_error("equation IR: a node of no kind");
}

template <class S>
void BasicEvaluator<S>::compileBlock(const eq::Block& block, Tape& tape) {
  for (const eq::Statement& s : block.statements) {
    switch (s.kind) {
      case eq::Statement::Kind::Set: {
        compile(s.value, tape, slotIndex(s.target));  // nothing to do for an alias
        // A value the computations so far were made of may have changed.
        const eq::Storage storage = program_.slot(s.target).storage;
        if (storage != eq::Storage::Kinematic && storage != eq::Storage::Local) computed_.clear();
        break;
      }
      case eq::Statement::Kind::Accumulate: {
        Instruction ins;
        ins.op = Instruction::Op::Add;
        ins.b = compile(s.value, tape);
        ins.result = ins.a = slotIndex(s.target);
        tape.code.push_back(ins);
        break;
      }
      case eq::Statement::Kind::Derivative:
        compile(s.value, tape,
                derivativeIndex_[static_cast<std::size_t>(program_.slot(s.target).stateIndex)]);
        break;
      case eq::Statement::Kind::Compute:
        computed_.clear();  // a fresh evaluation
        compileBlock(program_.kinematics, tape);
        break;
      case eq::Statement::Kind::ReturnIfAny: {
        Instruction ins;
        ins.op = Instruction::Op::ReturnIfAny;
        ins.result = compile(s.value, tape);
        tape.code.push_back(ins);
        break;
      }
      case eq::Statement::Kind::Output:
        compile(s.value, tape, outputIndex_[static_cast<std::size_t>(s.target)]);
        break;
    }
  }
}

template <class S>
BasicEvaluator<S>::BasicEvaluator(const eq::Program& program) : program_(program) {
  for (const eq::Slot& s : program_.slots) slotIndex_.push_back(allocate(s.type));
  stateIndex_.assign(static_cast<std::size_t>(program_.stateSize), -1);
  for (std::size_t i = 0; i < program_.slots.size(); ++i)
    if (program_.slots[i].storage == eq::Storage::State)
      stateIndex_[static_cast<std::size_t>(program_.slots[i].stateIndex)] = slotIndex_[i];
  for (int i = 0; i < program_.stateSize; ++i) derivativeIndex_.push_back(allocate(eq::Type::Real));
  for (std::size_t c = 0; c < program_.columns.size(); ++c)
    outputIndex_.push_back(allocate(eq::Type::Real));
  timeIndex_ = slotIndex(program_.time);
  crankSpeedIndex_ = slotIndex(program_.crankSpeed);
  staticIndex_ = slotIndex(program_.staticMode);
  if (program_.halt >= 0) haltIndex_ = slotIndex(program_.halt);

  // A kinematic quantity that is another slot's value (an arm's rate is its
  // state's), and a derivative that is a state (d angle/dt = rate), share
  // that slot's storage: no copy is made of them.
  for (const eq::Statement& s : program_.kinematics.statements) {
    const eq::Node& value = program_.node(s.value);
    if (s.kind == eq::Statement::Kind::Set && value.kind == eq::Node::Kind::Slot)
      slotIndex_[static_cast<std::size_t>(s.target)] = slotIndex(value.slot);
  }
  for (const eq::Statement& s : program_.rhs.statements) {
    if (s.kind != eq::Statement::Kind::Derivative) continue;
    const eq::Node& value = program_.node(s.value);
    if (value.kind == eq::Node::Kind::Slot &&
        program_.slot(value.slot).storage == eq::Storage::State)
      derivativeIndex_[static_cast<std::size_t>(program_.slot(s.target).stateIndex)] =
          slotIndex(value.slot);
  }

  // The constants, once.
  const auto compileTape = [&](const eq::Block& block, Tapes& tapes) {
    for (const bool frozen : {false, true}) {
      compilingStatic_ = frozen;
      computed_.clear();
      compileBlock(block, tapes[frozen ? 1 : 0]);
    }
  };
  Tapes constants;
  compileTape(program_.constants, constants);
  compileTape(program_.operatingPoint, operatingPoint_);
  compileTape(program_.rhs, rhs_);
  // The guards' values, after one evaluation of the kinematics.
  for (const eq::Guard& g : program_.guards)
    (void)g, guardIndex_.push_back(allocate(eq::Type::Real));
  for (const bool frozen : {false, true}) {
    compilingStatic_ = frozen;
    computed_.clear();
    Tape& tape = guards_[frozen ? 1 : 0];
    compileBlock(program_.kinematics, tape);
    for (std::size_t i = 0; i < program_.guards.size(); ++i)
      compile(program_.guards[i].value, tape, guardIndex_[i]);
  }
  compilingStatic_ = false;
  for (const eq::Guard& g : program_.guards) {
    guardLabels_.emplace_back();
    computed_.clear();
    guardLabel_.push_back(compile(g.label, guardLabels_.back()));
    switches_.emplace_back();
    compileTape(g.onSwitch, switches_.back());
  }
  compileTape(program_.afterSwitch, afterSwitch_);
  compileTape(program_.reset, reset_);
  compileTape(program_.outputs, outputs_);
  compileTape(program_.energy, energy_);
  compileTape(program_.dissipation, power_);
  compileTape(program_.infeasibility, infeasibility_);
  if (program_.energy.result >= 0) energyIndex_ = slotIndex(program_.energy.result);
  if (program_.dissipation.result >= 0) powerIndex_ = slotIndex(program_.dissipation.result);
  // Every arena has its size now: the members' addresses are fixed.
  for (Tapes* tapes : {&constants, &operatingPoint_, &rhs_, &guards_, &afterSwitch_, &reset_,
                       &outputs_, &energy_, &power_, &infeasibility_})
    for (Tape& tape : *tapes) resolve(tape);
  for (Tapes& tapes : switches_)
    for (Tape& tape : tapes) resolve(tape);
  for (Tape& tape : guardLabels_) resolve(tape);
  run(constants[0]);
}

template <class S>
void BasicEvaluator<S>::resolve(Tape& tape) {
  for (Instruction& ins : tape.code) {
    if (ins.op != Instruction::Op::Field) continue;
    ins.from = frame_.address(ins.structure, ins.a) + ins.b;
    ins.to = frame_.address(ins.type, ins.result);
  }
}

template <class S>
int BasicEvaluator<S>::run(const Tape& tape) {
  const std::size_t end = tape.code.size();
  S* const r = frame_.reals();  // the arenas do not grow once compiled
  for (std::size_t pc = 0; pc < end;) {
    const Instruction& ins = tape.code[pc];
    switch (ins.op) {
      case Instruction::Op::Call:
        ins.run(frame_, ins);
        ++pc;
        break;
      case Instruction::Op::Add:
        r[ins.result] = r[ins.a] + r[ins.b];
        ++pc;
        break;
      case Instruction::Op::Subtract:
        r[ins.result] = r[ins.a] - r[ins.b];
        ++pc;
        break;
      case Instruction::Op::Multiply:
        r[ins.result] = r[ins.a] * r[ins.b];
        ++pc;
        break;
      case Instruction::Op::Divide:
        r[ins.result] = r[ins.a] / r[ins.b];
        ++pc;
        break;
      case Instruction::Op::Field:
        // A double or a point, copied by a constant size (no call of memcpy).
        if (ins.size == sizeof(double))
          std::memcpy(ins.to, ins.from, sizeof(double));
        else if (ins.size == 2 * sizeof(double))
          std::memcpy(ins.to, ins.from, 2 * sizeof(double));
        else
          std::memcpy(ins.to, ins.from, ins.size);
        ++pc;
        break;
      case Instruction::Op::JumpUnless:
        pc = frame_.template at<bool>(ins.result) ? pc + 1 : static_cast<std::size_t>(ins.target);
        break;
      case Instruction::Op::Jump:
        pc = static_cast<std::size_t>(ins.target);
        break;
      case Instruction::Op::ReturnIfAny:
        if (!frame_.template at<std::string>(ins.result).empty()) return ins.result;
        ++pc;
        break;
    }
  }
  return -1;
}

template <class S>
void BasicEvaluator<S>::load(double t, const S* y) {
  frame_.template at<S>(timeIndex_) = t;
  for (std::size_t i = 0; i < stateIndex_.size(); ++i)
    if (stateIndex_[i] >= 0) frame_.template at<S>(stateIndex_[i]) = y[i];
}

template <class S>
void BasicEvaluator<S>::store(S* y) {
  for (std::size_t i = 0; i < stateIndex_.size(); ++i)
    if (stateIndex_[i] >= 0) y[i] = frame_.template at<S>(stateIndex_[i]);
}

template <class S>
void BasicEvaluator<S>::setOperatingPoint(double crankSpeed) {
  frame_.template at<S>(crankSpeedIndex_) = crankSpeed;
  run(chosen(operatingPoint_));
}

template <class S>
void BasicEvaluator<S>::setUniformCrank(bool on) {
  if (program_.uniformCrank >= 0) frame_.template at<bool>(slotIndex(program_.uniformCrank)) = on;
}

template <class S>
void BasicEvaluator<S>::setStaticMode(bool on) {
  frame_.template at<bool>(staticIndex_) = on;
  staticMode_ = on;
}

template <class S>
void BasicEvaluator<S>::rhs(double t, const S* y, S* dy) {
  load(t, y);
  run(chosen(rhs_));
  for (std::size_t i = 0; i < derivativeIndex_.size(); ++i)
    dy[i] = frame_.template at<S>(derivativeIndex_[i]);
}

template <class S>
void BasicEvaluator<S>::guards(double t, const S* y, S* g) {
  load(t, y);
  run(chosen(guards_));
  for (std::size_t i = 0; i < guardIndex_.size(); ++i) g[i] = frame_.template at<S>(guardIndex_[i]);
}

template <class S>
std::string BasicEvaluator<S>::guardName(int guard) {
  if (guard < 0 || guard >= static_cast<int>(guardLabels_.size()))
    return "guard " + std::to_string(guard);
  run(guardLabels_[static_cast<std::size_t>(guard)]);
  return frame_.template at<std::string>(guardLabel_[static_cast<std::size_t>(guard)]);
}

template <class S>
void BasicEvaluator<S>::switchModes(const std::vector<int>& fired, double t, S* y) {
  load(t, y);
  if (haltIndex_ >= 0) frame_.template at<std::string>(haltIndex_).clear();
  for (const int g : fired)
    if (g >= 0 && g < static_cast<int>(switches_.size()))
      run(chosen(switches_[static_cast<std::size_t>(g)]));
  run(chosen(afterSwitch_));
  store(y);
}

template <class S>
void BasicEvaluator<S>::resetModes(double t, const S* y) {
  load(t, y);
  run(chosen(reset_));
}

template <class S>
void BasicEvaluator<S>::outputs(double t, const S* y, S* values) {
  load(t, y);
  run(chosen(outputs_));
  for (std::size_t c = 0; c < outputIndex_.size(); ++c)
    values[c] = frame_.template at<S>(outputIndex_[c]);
}

template <class S>
S BasicEvaluator<S>::energy(double t, const S* y) {
  load(t, y);
  run(chosen(energy_));
  return frame_.template at<S>(energyIndex_);
}

template <class S>
S BasicEvaluator<S>::dissipatedPower(double t, const S* y) {
  load(t, y);
  run(chosen(power_));
  return frame_.template at<S>(powerIndex_);
}

template <class S>
std::string BasicEvaluator<S>::infeasibility(double t, const S* y) {
  load(t, y);
  const int found = run(chosen(infeasibility_));
  return found >= 0 ? frame_.template at<std::string>(found) : std::string();
}

template <class S>
const rt::SourceTable& BasicEvaluator<S>::sources() {
  return frame_.template at<rt::SourceTable>(slotIndex(program_.sources));
}

template <class S>
std::string BasicEvaluator<S>::haltReason() {
  return haltIndex_ >= 0 ? frame_.template at<std::string>(haltIndex_) : std::string();
}

template class BasicFrame<double>;
template class BasicFrame<rt::Dual>;
template class BasicEvaluator<double>;
template class BasicEvaluator<rt::Dual>;

}  // namespace beltc::interp

// The evaluator of the equation IR (compiler/equations.hpp): each block is
// compiled once into a tape of kernel calls over slot indices, run against a
// frame that holds one arena of values per type. The arenas are sized when
// the program is compiled; evaluating allocates nothing (lists keep their
// capacity). It knows no element: what a kernel does is the runtime's, what
// it is called on is the program's.
//
// It is written for the state's scalar type S: double for `beltc sim` and
// the differential tests (Evaluator), rt::Dual for the exact Jacobian of the
// right-hand side (TangentEvaluator, interpreted_model.hpp): the same tapes,
// with every value that can depend on the state (a Real, a point, a
// direction, a span's partials, an arm's position, a strut's geometry)
// carrying its derivative along one seeded direction, and the kernels on
// those types called in their rt::Dual instantiation (kernels.hpp). A kernel
// written for double only is called on the values; should a derivative
// reach it, that is an error naming it (a kernel to be written for T).
#pragma once

#include <array>
#include <deque>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "beltc/runtime/dual.hpp"
#include "compiler/equations.hpp"

namespace beltc::interp {

namespace detail {
// Where the values of a runtime parameter type are kept.
template <class T>
struct StorageOf {
  using type = std::remove_cvref_t<T>;
};
template <>
struct StorageOf<std::string_view> {
  using type = std::string;
};
// A list the runtime takes as a span is kept as a vector of its items.
template <class T>
struct StorageOf<std::span<const T>> {
  using type = std::vector<T>;
};
// bool has no vector of its own elements.
template <class T>
using ArenaOf = std::conditional_t<std::is_same_v<T, bool>, std::deque<bool>, std::vector<T>>;

// How a value of a stored type is kept on the scalar type S: the types that
// can depend on the state on S, the rest as they are.
template <class S, class X>
struct OnScalar {
  using type = X;
};
template <class S>
struct OnScalar<S, double> {
  using type = S;
};
template <class S>
struct OnScalar<S, rt::Point> {
  using type = rt::BasicPoint<S>;
};
template <class S>
struct OnScalar<S, rt::Direction> {
  using type = rt::BasicDirection<S>;
};
template <class S>
struct OnScalar<S, rt::SpanStretchPartials> {
  using type = rt::BasicSpanStretchPartials<S>;
};
template <class S>
struct OnScalar<S, rt::ArmPosition> {
  using type = rt::BasicArmPosition<S>;
};
template <class S>
struct OnScalar<S, rt::StrutGeometry> {
  using type = rt::BasicStrutGeometry<S>;
};
template <class S>
struct OnScalar<S, rt::SlipLink> {
  using type = rt::BasicSlipLink<S>;
};
// A list whose items depend on the state: the route of the slip rates.
template <class S>
struct OnScalar<S, std::vector<rt::SlipLink>> {
  using type = std::vector<rt::BasicSlipLink<S>>;
};
}  // namespace detail

template <class S, class X>
using OnScalar = typename detail::OnScalar<S, X>::type;

template <class T>
using StorageOf = typename detail::StorageOf<std::remove_cvref_t<T>>::type;

template <class S>
class BasicFrame;

template <class S>
struct BasicInstruction {
  // Arithmetic on Reals is done in the loop itself (a, b: the operands'
  // indices); every other kernel is a Call.
  enum class Op : std::uint8_t {
    Call,
    Add,
    Subtract,
    Multiply,
    Divide,
    Field,
    JumpUnless,
    Jump,
    ReturnIfAny
  } op = Op::Call;
  void (*run)(BasicFrame<S>&, const BasicInstruction&) = nullptr;  // Call
  int result = -1;   // Call and arithmetic: the arena index of the result; JumpUnless: the flag's
  int first = 0;     // Call: where its operands' indices start in Frame::operands
  int target = 0;    // jumps: the instruction to go on at
  int a = 0, b = 0;  // arithmetic; Field: the structure's index and the field's byte offset
  // Field: a member of a structure of doubles (a partial, a centre's x),
  // copied in place; its addresses are set once the arenas are complete.
  eq::Type structure = eq::Type::Real, type = eq::Type::Real;
  const char* from = nullptr;
  char* to = nullptr;
  std::size_t size = 0;
};

template <class S>
class BasicFrame {
 public:
  template <class T>
  T& at(int index) {
    return std::get<detail::ArenaOf<T>>(arenas_)[static_cast<std::size_t>(index)];
  }
  template <class T>
  int allocate() {
    auto& arena = std::get<detail::ArenaOf<T>>(arenas_);
    arena.emplace_back();
    return static_cast<int>(arena.size()) - 1;
  }
  const int* operands(int first) const { return operands_.data() + first; }
  S* reals() { return std::get<std::vector<S>>(arenas_).data(); }
  // The address of a value (for the Field instructions, once no arena grows).
  char* address(eq::Type type, int index);
  std::vector<int>& operandList() { return operands_; }

 private:
  // One arena per type (the last one, of no type, ends the list).
  std::tuple<
#define BELTC_EQ_ARENA_MEMBER(id, storage, spelling) detail::ArenaOf<OnScalar<S, storage>>,
      BELTC_EQ_TYPES(BELTC_EQ_ARENA_MEMBER)
#undef BELTC_EQ_ARENA_MEMBER
          std::vector<char>>
      arenas_;
  std::vector<int> operands_;
};

// A compiled program: where each slot is, and a tape per block.
template <class S>
class BasicEvaluator {
 public:
  using Frame = BasicFrame<S>;
  using Instruction = BasicInstruction<S>;

  explicit BasicEvaluator(const eq::Program& program);
  BasicEvaluator(const BasicEvaluator&) = delete;
  BasicEvaluator& operator=(const BasicEvaluator&) = delete;

  const eq::Program& program() const { return program_; }

  // The blocks, on the state `y` (size stateSize()) at time t.
  void setOperatingPoint(double crankSpeed);
  void setStaticMode(bool on);
  void setUniformCrank(bool on);
  void rhs(double t, const S* y, S* dy);
  void guards(double t, const S* y, S* g);
  std::string guardName(int guard);
  // Runs the switches of the guards that fired (in order), then the block
  // after them; y is updated where a switch resets a state.
  void switchModes(const std::vector<int>& fired, double t, S* y);
  void resetModes(double t, const S* y);
  void outputs(double t, const S* y, S* values);
  S energy(double t, const S* y);
  S dissipatedPower(double t, const S* y);
  std::string infeasibility(double t, const S* y);
  std::string haltReason();
  // Where the drive file declares its elements (a constant of the program).
  const rt::SourceTable& sources();
  // The modes (every Mode slot) of another evaluator of the same program,
  // on its scalar type: a linearisation in the modes a run has now (a
  // pulley's slip, which the state does not tell).
  template <class O>
  void takeModesOf(BasicEvaluator<O>& other) {
    for (std::size_t s = 0; s < program_.slots.size(); ++s) {
      const eq::Slot& slot = program_.slots[s];
      if (slot.storage != eq::Storage::Mode) continue;
      const int to = slotIndex_[s], from = other.slotIndex_[s];
      switch (slot.type) {
#define BELTC_EQ_TAKE_MODE(id, storage, spelling)                                      \
  case eq::Type::id:                                                                   \
    if constexpr (std::is_constructible_v<OnScalar<S, storage>, OnScalar<O, storage>>) \
      frame_.template at<OnScalar<S, storage>>(to) =                                   \
          OnScalar<S, storage>(other.frame_.template at<OnScalar<O, storage>>(from));  \
    else                                                                               \
      throw std::logic_error("equation IR: a mode of a type not taken across");        \
    break;
        BELTC_EQ_TYPES(BELTC_EQ_TAKE_MODE)
#undef BELTC_EQ_TAKE_MODE
      }
    }
  }

 private:
  struct Tape {
    std::vector<Instruction> code;
  };
  // A block's tape for the dynamic model and for the static equilibrium: the
  // static flag is known when a tape is chosen, so that neither has to test
  // it (a selection on it compiles to its one branch).
  using Tapes = std::array<Tape, 2>;
  template <class>
  friend class BasicEvaluator;
  const Tape& chosen(const Tapes& tapes) const {
    return tapes[staticMode_ ? 1 : 0];
  }
  // Runs a tape; returns the index of a non-empty Text it returned, or -1.
  int run(const Tape& tape);
  void load(double t, const S* y);
  void store(S* y);
  void compileBlock(const eq::Block& block, Tape& tape);
  // The Field instructions' addresses, once every arena has its size.
  void resolve(Tape& tape);
  // The arena index holding the node's value, computed by instructions
  // appended to the tape (into `destination` when given).
  int compile(eq::NodeId node, Tape& tape, int destination = -1);
  int slotIndex(eq::SlotId slot) const {
    return slotIndex_[static_cast<std::size_t>(slot)];
  }
  // Where a literal of this value is (each value stored once).
  int literalIndex(const eq::Node& literal);
  int allocate(eq::Type type);
  void emitCopy(eq::Type type, int from, int to, Tape& tape);

  eq::Program program_;
  Frame frame_;
  std::vector<int> slotIndex_;        // per slot: its index in its type's arena
  std::vector<int> stateIndex_;       // per state entry: its Real arena index (-1: none)
  std::vector<int> derivativeIndex_;  // per state entry: where its derivative goes
  std::vector<int> outputIndex_;      // per output column
  std::vector<int> guardIndex_;       // per guard: where its value goes
  std::vector<int> guardLabel_;       // per guard: where its label goes (a Text)
  int timeIndex_ = -1, crankSpeedIndex_ = -1, staticIndex_ = -1, haltIndex_ = -1;
  int energyIndex_ = -1, powerIndex_ = -1;
  Tapes operatingPoint_, rhs_, guards_, afterSwitch_, reset_, outputs_, energy_, power_,
      infeasibility_;
  bool staticMode_ = false;
  bool compilingStatic_ = false;  // the variant being compiled
  // Calls already on the tape being compiled, by kernel and operands: a call
  // of a pure kernel on the same values is computed once (until a
  // Compute or a write of a mode, a state or a parameter invalidates them).
  std::map<std::vector<int>, int> computed_;
  std::map<std::pair<int, std::string>, int> literals_;
  std::vector<Tape> guardLabels_;
  std::vector<Tapes> switches_;
};

using Evaluator = BasicEvaluator<double>;
using TangentEvaluator = BasicEvaluator<rt::Dual>;
extern template class BasicEvaluator<double>;
extern template class BasicEvaluator<rt::Dual>;

}  // namespace beltc::interp

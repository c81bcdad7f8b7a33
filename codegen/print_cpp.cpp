#include "codegen/print_cpp.hpp"

#include <set>
#include <vector>

#include "codegen/emitter.hpp"

namespace beltc::codegen {

namespace {
constexpr int kWidth = 100;
constexpr int kCall = 9, kProduct = 5, kSum = 4, kSelection = 1;

std::string spaces(int n) {
  return std::string(static_cast<std::size_t>(n), ' ');
}

// A `//` comment at `indent`, its words wrapped within 100 columns.
void comment(std::ostream& out, int indent, const std::string& text) {
  std::string line;
  std::size_t start = 0;
  const std::string words = commentText(text);
  while (start < words.size()) {
    std::size_t end = words.find(' ', start);
    if (end == std::string::npos) end = words.size();
    const std::string word = words.substr(start, end - start);
    if (!line.empty() && indent + 3 + static_cast<int>(line.size() + 1 + word.size()) > kWidth) {
      out << spaces(indent) << "// " << line << "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) out << spaces(indent) << "// " << line << "\n";
}

// The slots a block accumulates into (declared without const).
void accumulated(const eq::Block& block, std::set<eq::SlotId>& slots) {
  for (const eq::Statement& s : block.statements)
    if (s.kind == eq::Statement::Kind::Accumulate) slots.insert(s.target);
}

}  // namespace

std::string stateLayout(const eq::Program& program) {
  std::string text = "[q, dq/dt] of its " + std::to_string(program.coordinateCount) +
                     (program.coordinateCount == 1 ? " coordinate" : " coordinates");
  std::vector<const eq::Slot*> rest(
      static_cast<std::size_t>(program.stateSize - 2 * program.coordinateCount), nullptr);
  for (const eq::Slot& s : program.slots)
    if (s.storage == eq::Storage::State && s.stateIndex >= 2 * program.coordinateCount)
      rest[static_cast<std::size_t>(s.stateIndex - 2 * program.coordinateCount)] = &s;
  for (std::size_t i = 0; i < rest.size(); ++i)
    text += (i == 0 ? ", then " : ", ") + rest[i]->comment;
  return text;
}

std::string ProgramPrinter::name(eq::SlotId slot) const {
  const eq::Slot& s = p_.slot(slot);
  switch (s.storage) {
    case eq::Storage::Time:
      return "t";
    case eq::Storage::State:
      return "y[" + s.name + "]";
    case eq::Storage::Kinematic:
      return "k." + s.name;
    default:
      return s.name;
  }
}

int ProgramPrinter::precedence(eq::NodeId id) const {
  const eq::Node& n = p_.node(id);
  if (n.kind == eq::Node::Kind::Select) return kSelection;
  if (n.kind != eq::Node::Kind::Call || eq::info(n.kernel).form != eq::Form::Infix) return kCall;
  const std::string op = eq::info(n.kernel).text;
  return op == "*" || op == "/" ? kProduct : kSum;
}

std::string ProgramPrinter::operand(eq::NodeId id, int minimum) const {
  const std::string text = flat(id);
  return precedence(id) < minimum ? "(" + text + ")" : text;
}

std::string ProgramPrinter::typeName(eq::Type type, std::size_t size) const {
  if (eq::isList(type))
    return "std::array<" + std::string(eq::spelling(type)) + ", " + std::to_string(size) + ">";
  return eq::spelling(type);
}

std::string ProgramPrinter::flat(eq::NodeId id) const {
  const eq::Node& n = p_.node(id);
  switch (n.kind) {
    case eq::Node::Kind::Literal:
      switch (n.type) {
        case eq::Type::Real:
          return literal(n.number);
        case eq::Type::Integer:
          return std::to_string(static_cast<int>(n.number));
        case eq::Type::Flag:
          return n.number != 0 ? "true" : "false";
        case eq::Type::Text:
          return quoted(n.text);
        default:
          return eq::enumerators(n.type).at(static_cast<std::size_t>(n.number));
      }
    case eq::Node::Kind::Slot:
      return name(n.slot);
    case eq::Node::Kind::Select:
      return operand(n.args[0], kSelection + 1) + " ? " + operand(n.args[1], kSelection + 1) +
             " : " + operand(n.args[2], kSelection);
    case eq::Node::Kind::List: {
      if (n.args.empty()) return "{}";
      std::string text = typeName(n.type, n.args.size()) + "{";
      for (std::size_t i = 0; i < n.args.size(); ++i) text += (i ? ", " : "") + flat(n.args[i]);
      return text + "}";
    }
    case eq::Node::Kind::Call:
      break;
  }
  const eq::KernelInfo& k = eq::info(n.kernel);
  const auto arguments = [&](std::size_t from) {
    std::string text;
    for (std::size_t i = from; i < n.args.size(); ++i)
      text += (i > from ? ", " : "") + flat(n.args[i]);
    return text;
  };
  switch (k.form) {
    case eq::Form::Call:
      return std::string(k.text) + "(" + arguments(0) + ")";
    case eq::Form::Aggregate:
      return std::string(k.text) + "{" + arguments(0) + "}";
    case eq::Form::Member:
      return operand(n.args[0], kCall) + "." + k.text;
    case eq::Form::Method:
      return operand(n.args[0], kCall) + "." + k.text + "(" + arguments(1) + ")";
    case eq::Form::Infix: {
      const int own = precedence(id);
      return operand(n.args[0], own) + " " + k.text + " " + operand(n.args[1], own + 1);
    }
  }
  return {};
}

// An expression from column `column` on, in lines of at most 100 columns
// with `reserve` columns left at the end of its last line (for what follows
// it: a comma, a parenthesis, an operator): a call that does not fit has its
// arguments on the next line, indented by 4, or one per line where they do
// not fit together.
std::string ProgramPrinter::laidOut(eq::NodeId id, int column, int reserve) const {
  const std::string text = flat(id);
  if (column + static_cast<int>(text.size()) + reserve <= kWidth) return text;
  const eq::Node& n = p_.node(id);
  const int inner = indent_ + 4;
  const std::string newline = "\n" + spaces(inner);
  const auto broken = [&](const std::string& head, std::size_t from, const char* open,
                          const char* close) {
    std::string together;
    for (std::size_t i = from; i < n.args.size(); ++i)
      together += (i > from ? ", " : "") + flat(n.args[i]);
    if (inner + static_cast<int>(together.size()) + 1 + reserve <= kWidth)
      return head + open + newline + together + close;
    std::string out = head + open;
    const int saved = indent_;
    indent_ = inner;
    for (std::size_t i = from; i < n.args.size(); ++i) {
      const bool last = i + 1 == n.args.size();
      out += newline + laidOut(n.args[i], inner, last ? 1 + reserve : 1) + (last ? "" : ",");
    }
    indent_ = saved;
    return out + close;
  };
  if (n.kind == eq::Node::Kind::List) return broken(typeName(n.type, n.args.size()), 0, "{", "}");
  if (n.kind == eq::Node::Kind::Select) {
    const int saved = indent_;
    indent_ = inner;
    const std::string out = operand(n.args[0], kSelection + 1) + newline + "? " +
                            laidOut(n.args[1], inner + 2, 0) + newline + ": " +
                            laidOut(n.args[2], inner + 2, reserve);
    indent_ = saved;
    return out;
  }
  if (n.kind != eq::Node::Kind::Call) return text;
  const eq::KernelInfo& k = eq::info(n.kernel);
  switch (k.form) {
    case eq::Form::Call:
      return broken(k.text, 0, "(", ")");
    case eq::Form::Aggregate:
      return broken(k.text, 0, "{", "}");
    case eq::Form::Method:
      return broken(operand(n.args[0], kCall) + "." + k.text, 1, "(", ")");
    case eq::Form::Member:
      return text;
    case eq::Form::Infix: {
      const int own = precedence(id);
      const std::string op = k.text;
      const auto side = [&](eq::NodeId a, int minimum, int at, int after) {
        return precedence(a) < minimum ? "(" + laidOut(a, at + 1, after + 1) + ")"
                                       : laidOut(a, at, after);
      };
      const int saved = indent_;
      indent_ = inner;
      const std::string out = side(n.args[0], own, column, static_cast<int>(op.size()) + 1) + " " +
                              op + newline + side(n.args[1], own + 1, inner, reserve);
      indent_ = saved;
      return out;
    }
  }
  return text;
}

void ProgramPrinter::assignment(std::ostream& out, const std::string& target, const char* op,
                                eq::NodeId value, int indent) const {
  indent_ = indent;
  const std::string head = spaces(indent) + target + " " + op + " ";
  const std::string one = flat(value);
  if (static_cast<int>(head.size() + one.size()) + 1 <= kWidth) {
    out << head << one << ";\n";
    return;
  }
  // Broken after the `=` where the expression alone fits on the next line.
  if (indent + 4 + static_cast<int>(one.size()) + 1 <= kWidth) {
    out << spaces(indent) << target << " " << op << "\n" << spaces(indent + 4) << one << ";\n";
    return;
  }
  out << head << laidOut(value, static_cast<int>(head.size()), 1) << ";\n";
}

void ProgramPrinter::statement(std::ostream& out, const eq::Statement& s, int indent,
                               bool& computed) const {
  if (!s.comment.empty()) comment(out, indent, s.comment);
  switch (s.kind) {
    case eq::Statement::Kind::Set: {
      const eq::Slot& slot = p_.slot(s.target);
      if (slot.storage == eq::Storage::Local)
        assignment(out, "const " + typeName(slot.type, 0) + " " + slot.name, "=", s.value, indent);
      else
        assignment(out, name(s.target), "=", s.value, indent);
      break;
    }
    case eq::Statement::Kind::Accumulate:
      assignment(out, name(s.target), "+=", s.value, indent);
      break;
    case eq::Statement::Kind::Derivative:
      assignment(out, "dy[" + p_.slot(s.target).name + "]", "=", s.value, indent);
      break;
    case eq::Statement::Kind::Compute:
      out << spaces(indent) << "const Kinematics k = kinematics(t, y);\n";
      computed = true;
      break;
    case eq::Statement::Kind::ReturnIfAny:
      indent_ = indent + 8;
      out << spaces(indent) << "if (const std::string why =\n"
          << spaces(indent + 8) << laidOut(s.value, indent + 8, 1) << ";\n"
          << spaces(indent + 8) << "!why.empty())\n"
          << spaces(indent + 2) << "return why;\n";
      break;
    case eq::Statement::Kind::Output:
      assignment(out, "out[" + p_.outputNames[static_cast<std::size_t>(s.target)] + "]", "=",
                 s.value, indent);
      break;
  }
}

void ProgramPrinter::block(std::ostream& out, const eq::Block& b, int indent) const {
  std::set<eq::SlotId> mutableLocals;
  accumulated(b, mutableLocals);
  bool computed = false;
  int scopes = 0;
  for (const eq::Statement& s : b.statements) {
    if (s.kind == eq::Statement::Kind::Compute && computed) {
      out << spaces(indent + 2 * scopes) << "{\n";
      ++scopes;
      out << spaces(indent + 2 * scopes) << "const Kinematics k = kinematics(t, y);\n";
      continue;
    }
    const int at = indent + 2 * scopes;
    if (s.kind == eq::Statement::Kind::Set && mutableLocals.count(s.target)) {
      const eq::Slot& slot = p_.slot(s.target);
      assignment(out, typeName(slot.type, 0) + " " + slot.name, "=", s.value, at);
      continue;
    }
    statement(out, s, at, computed);
  }
  for (; scopes > 0; --scopes) out << spaces(indent + 2 * (scopes - 1)) << "}\n";
}

std::string ProgramPrinter::listSize(eq::SlotId slot) const {
  for (const eq::Block* b : {&p_.constants, &p_.operatingPoint})
    for (const eq::Statement& s : b->statements)
      if (s.target == slot && s.kind == eq::Statement::Kind::Set)
        return std::to_string(p_.node(s.value).args.size());
  return "0";
}

void ProgramPrinter::constants(std::ostream& out) {
  for (const eq::Statement& s : p_.constants.statements) {
    const eq::Slot& slot = p_.slot(s.target);
    if (slot.type == eq::Type::Spline) continue;  // not a literal type: a member
    if (slot.source.valid()) out << "\n";         // an element's first constant
    if (!slot.comment.empty()) comment(out, 0, slot.comment);
    const eq::Node& n = p_.node(s.value);
    if (eq::isList(slot.type)) {
      // Numbers four to a line, anything else one a line.
      const std::size_t perLine = slot.type == eq::Type::RealList ? 4 : 1;
      out << "constexpr " << typeName(slot.type, n.args.size()) << " " << slot.name << " = {"
          << (slot.unit.empty() ? "" : "  // " + slot.unit);
      for (std::size_t i = 0; i < n.args.size(); ++i)
        out << (i % perLine == 0 ? "\n    " : " ") << flat(n.args[i])
            << (i + 1 < n.args.size() ? "," : "");
      out << "};\n";
      continue;
    }
    std::ostringstream line;
    assignment(line, "constexpr " + typeName(slot.type, 0) + " " + slot.name, "=", s.value, 0);
    std::string text = line.str();
    if (!slot.unit.empty() && text.find('\n') == text.size() - 1 &&
        text.size() + slot.unit.size() + 4 <= kWidth)
      text.insert(text.size() - 1, "  // " + slot.unit);
    out << text;
  }
  out << "\n";
}

void ProgramPrinter::driveClass(std::ostream& out, const std::string& interface) {
  out << "class Drive {\n public:\n"
      << "  static constexpr int kStateSize = " << p_.stateSize << ";\n"
      << "  static constexpr int kCoordinates = " << p_.coordinateCount << ";\n"
      << "  using State = Eigen::Matrix<double, kStateSize, 1>;\n"
      << interface << "\n";
  // The state, guards and outputs by name.
  std::vector<const eq::Slot*> states(static_cast<std::size_t>(p_.stateSize), nullptr);
  for (const eq::Slot& s : p_.slots)
    if (s.storage == eq::Storage::State) states[static_cast<std::size_t>(s.stateIndex)] = &s;
  out << "  // The state: " << stateLayout(p_) << ".\n  enum StateSlot : int {\n";
  for (const eq::Slot* s : states) out << "    " << s->name << ",  // " << s->unit << "\n";
  out << "  };\n  enum GuardSlot : int {\n";
  for (const eq::Guard& g : p_.guards) out << "    " << g.name << ",\n";
  out << "    kGuardCount\n  };\n  enum OutputSlot : int {  // in the order of outputColumns()\n";
  for (const std::string& name : p_.outputNames) out << "    " << name << ",\n";
  out << "  };\n\n";

  // Constructor: the constants that are no literal types.
  out << "  Drive() {";
  bool any = false;
  for (const eq::Statement& s : p_.constants.statements)
    if (p_.slot(s.target).type == eq::Type::Spline) {
      out << "\n";
      assignment(out, p_.slot(s.target).name, "=", s.value, 4);
      any = true;
    }
  out << (any ? "  " : "") << "}\n\n";
  // Where the elements are declared, and what each coordinate's equation
  // balances there (for the messages of the static equilibrium).
  out << "  rt::SourceTable sources() const { return " << name(p_.sources) << "; }\n"
      << "  std::string coordinateName(int i) const {\n"
      << "    static constexpr std::array<std::string_view, kCoordinates> names = {\n";
  for (const std::string& n : p_.coordinateNames) out << "        " << quoted(n) << ",\n";
  out << "    };\n    static constexpr std::array<int, kCoordinates> elements = {";
  for (std::size_t i = 0; i < p_.coordinateSources.size(); ++i)
    out << (i ? ", " : "") << p_.coordinateSources[i];
  out << "};\n"
      << "    const std::size_t k = static_cast<std::size_t>(i);\n"
      << "    return std::string(names[k]) + \" (\" + rt::where(" << name(p_.sources)
      << ", elements[k]) + \")\";\n  }\n\n";

  out << "  void setOperatingPoint(double crankSpeed) {\n"
      << "    crankSpeed_ = crankSpeed;\n";
  block(out, p_.operatingPoint, 4);
  out << "  }\n"
      << "  // Switches static_ on or off.\n"
      << "  void setStaticMode(bool on) { static_ = on; }\n\n";

  out << "  // Equations of motion.\n"
      << "  void rhs(double t, const State& y, State& dy) const {\n";
  block(out, p_.rhs, 4);
  out << "  }\n\n";

  out << "  // Events: each guard is >= 0 while its mode holds.\n"
      << "  int guardCount() const { return kGuardCount; }\n"
      << "  void guards(double t, const State& y, double* g) const {\n"
      << "    const Kinematics k = kinematics(t, y);\n";
  for (const eq::Guard& g : p_.guards) assignment(out, "g[" + g.name + "]", "=", g.value, 4);
  out << "  }\n"
      << "  std::string guardName(int g) const {\n"
      << "    switch (g) {\n";
  for (const eq::Guard& g : p_.guards) {
    indent_ = 8;
    out << "      case " << g.name << ":\n"
        << "        return " << laidOut(g.label, 15, 1) << ";\n";
  }
  out << "    }\n    return \"guard \" + std::to_string(g);\n  }\n";
  out << "  void switchModes(const std::vector<int>& fired, [[maybe_unused]] double t,\n"
      << "                   [[maybe_unused]] State& y) {\n";
  if (p_.halt >= 0)
    out << "    " << name(p_.halt) << ".clear();  // says whether a switch ends the run\n";
  out << "    for (const int g : fired) {\n      switch (g) {\n";
  for (const eq::Guard& g : p_.guards) {
    out << "        case " << g.name << ":" << (g.halts ? "  // the simulation ends" : "") << "\n";
    block(out, g.onSwitch, 10);
    out << "          break;\n";
  }
  out << "      }\n    }\n";
  block(out, p_.afterSwitch, 4);
  out << "  }\n"
      << "  void resetModes([[maybe_unused]] double t, [[maybe_unused]] const State& y) {\n";
  block(out, p_.reset, 4);
  out << "  }\n";
  if (p_.halt >= 0)
    out << "  // Set when a guard ends the simulation (hybrid.hpp).\n"
        << "  std::string haltReason() const { return " << name(p_.halt) << "; }\n";
  out << "\n  // Outputs, in the order of outputColumns() (SI units).\n"
      << "  void outputs(double t, const State& y, double* out) const {\n";
  block(out, p_.outputs, 4);
  out << "  }\n\n"
      << "  // Energy of the deviation motion, and the power taken and not stored.\n"
      << "  double energy(double t, const State& y) const {\n";
  block(out, p_.energy, 4);
  out << "    return " << name(p_.energy.result) << ";\n  }\n"
      << "  double dissipatedPower(double t, const State& y) const {\n";
  block(out, p_.dissipation, 4);
  out << "    return " << name(p_.dissipation.result) << ";\n  }\n\n"
      << "  // Why the state is not a position the drive can take; empty when it is one.\n"
      << "  std::string infeasibility([[maybe_unused]] double t,\n"
      << "                            [[maybe_unused]] const State& y) const {\n";
  block(out, p_.infeasibility, 4);
  out << "    return {};\n  }\n\n";

  // The kinematics: what every function starts from.
  out << " private:\n  struct Kinematics {\n";
  for (const eq::Slot& s : p_.slots)
    if (s.storage == eq::Storage::Kinematic)
      out << "    " << typeName(s.type, 0) << " " << s.name << ";"
          << (s.unit.empty() ? "" : "  // " + s.unit) << "\n";
  out << "  };\n\n"
      << "  Kinematics kinematics([[maybe_unused]] double t, const State& y) const {\n"
      << "    Kinematics k;\n";
  bool computed = true;
  for (const eq::Statement& s : p_.kinematics.statements) {
    const eq::Slot& slot = p_.slot(s.target);
    if (!slot.comment.empty()) comment(out, 4, slot.comment);
    statement(out, s, 4, computed);
  }
  out << "    return k;\n  }\n\n";

  // Members: the operating point, the modes, the constants of no literal type.
  for (const eq::Slot& s : p_.slots) {
    const eq::SlotId id = static_cast<eq::SlotId>(&s - p_.slots.data());
    switch (s.storage) {
      case eq::Storage::Parameter:
        if (!s.comment.empty()) comment(out, 2, s.comment);
        out << "  " << typeName(s.type, std::stoul(listSize(id))) << " " << s.name
            << (s.type == eq::Type::Flag ? " = false" : "{}") << ";\n";
        break;
      case eq::Storage::Mode:
        out << "  " << typeName(s.type, 0) << " " << s.name;
        if (!eq::enumerators(s.type).empty()) out << " = " << eq::enumerators(s.type).front();
        out << ";\n";
        break;
      case eq::Storage::Constant:
        if (s.type == eq::Type::Spline)
          out << "  " << typeName(s.type, 0) << " " << s.name << ";\n";
        break;
      default:
        break;
    }
  }
  out << "};\n\n";
}

}  // namespace beltc::codegen

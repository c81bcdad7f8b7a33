#include "codegen/print_cpp.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "codegen/emitter.hpp"

namespace beltc::codegen {

namespace {
constexpr int kCall = 9, kProduct = 5, kSum = 4, kSelection = 1;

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

void ProgramPrinter::assignment(CppWriter& w, const std::string& target, const char* op,
                                eq::NodeId value) const {
  const int indent = w.column();
  indent_ = indent;
  const std::string head = target + " " + op + " ";
  const std::string one = flat(value);
  if (indent + static_cast<int>(head.size() + one.size()) + 1 <= kWidth) {
    w.line(head + one + ";");
    return;
  }
  // Broken after the `=` where the expression alone fits on the next line.
  if (indent + 4 + static_cast<int>(one.size()) + 1 <= kWidth) {
    w.line(target + " " + op + "\n" + spaces(indent + 4) + one + ";");
    return;
  }
  w.line(head + laidOut(value, indent + static_cast<int>(head.size()), 1) + ";");
}

void ProgramPrinter::statement(CppWriter& w, const eq::Statement& s, bool& computed) const {
  if (!s.comment.empty()) w.comment(s.comment);
  switch (s.kind) {
    case eq::Statement::Kind::Set: {
      const eq::Slot& slot = p_.slot(s.target);
      if (slot.storage == eq::Storage::Local)
        assignment(w, "const " + typeName(slot.type, 0) + " " + slot.name, "=", s.value);
      else
        assignment(w, name(s.target), "=", s.value);
      break;
    }
    case eq::Statement::Kind::Accumulate:
      assignment(w, name(s.target), "+=", s.value);
      break;
    case eq::Statement::Kind::Derivative:
      assignment(w, "dy[" + p_.slot(s.target).name + "]", "=", s.value);
      break;
    case eq::Statement::Kind::Compute:
      w.line("const Kinematics k = kinematics(t, y);");
      computed = true;
      break;
    case eq::Statement::Kind::ReturnIfAny: {
      const int indent = w.column();
      indent_ = indent + 8;
      w.line("if (const std::string why =");
      w.indent(8);
      w.line(laidOut(s.value, indent + 8, 1) + ";");
      w.line("!why.empty())");
      w.outdent(6);
      w.line("return why;");
      w.outdent(2);
      break;
    }
    case eq::Statement::Kind::Output:
      assignment(w, "out[" + p_.outputNames[static_cast<std::size_t>(s.target)] + "]", "=",
                 s.value);
      break;
  }
}

void ProgramPrinter::block(CppWriter& w, const eq::Block& b) const {
  std::set<eq::SlotId> mutableLocals;
  accumulated(b, mutableLocals);
  bool computed = false;
  int scopes = 0;
  for (const eq::Statement& s : b.statements) {
    if (s.kind == eq::Statement::Kind::Compute && computed) {
      w.open("{");
      ++scopes;
      w.line("const Kinematics k = kinematics(t, y);");
      continue;
    }
    if (s.kind == eq::Statement::Kind::Set && mutableLocals.count(s.target)) {
      const eq::Slot& slot = p_.slot(s.target);
      assignment(w, typeName(slot.type, 0) + " " + slot.name, "=", s.value);
      continue;
    }
    statement(w, s, computed);
  }
  for (; scopes > 0; --scopes) w.close();
}

std::string ProgramPrinter::listSize(eq::SlotId slot) const {
  for (const eq::Block* b : {&p_.constants, &p_.operatingPoint, &p_.kinematics})
    for (const eq::Statement& s : b->statements)
      if (s.target == slot && s.kind == eq::Statement::Kind::Set)
        return std::to_string(p_.node(s.value).args.size());
  return "0";
}

void ProgramPrinter::constants(CppWriter& w) {
  for (const eq::Statement& s : p_.constants.statements) {
    const eq::Slot& slot = p_.slot(s.target);
    if (slot.type == eq::Type::Spline) continue;  // not a literal type: a member
    if (slot.source.valid()) w.line();            // an element's first constant
    if (!slot.comment.empty()) w.comment(slot.comment);
    const eq::Node& n = p_.node(s.value);
    if (eq::isList(slot.type)) {
      // Numbers four to a line (an entry changed changes one line), anything
      // else one a line.
      const std::size_t perLine = slot.type == eq::Type::RealList ? 4 : 1;
      w.line("constexpr " + typeName(slot.type, n.args.size()) + " " + slot.name + " = {" +
             (slot.unit.empty() ? "" : "  // " + slot.unit));
      w.indent(4);
      for (std::size_t i = 0; i < n.args.size(); i += perLine) {
        std::string line;
        for (std::size_t j = i; j < std::min(i + perLine, n.args.size()); ++j)
          line += (j > i ? " " : "") + flat(n.args[j]) + (j + 1 < n.args.size() ? "," : "");
        w.line(line + (i + perLine >= n.args.size() ? "};" : ""));
      }
      w.outdent(4);
      if (n.args.empty()) w.line("};");
      continue;
    }
    CppWriter line;
    assignment(line, "constexpr " + typeName(slot.type, 0) + " " + slot.name, "=", s.value);
    std::string text = line.text();
    if (!slot.unit.empty() && text.find('\n') == text.size() - 1 &&
        static_cast<int>(text.size() + slot.unit.size()) + 4 <= kWidth)
      text.insert(text.size() - 1, "  // " + slot.unit);
    text.pop_back();  // the writer's newline
    w.line(text);
  }
  w.line();
}

void ProgramPrinter::driveClass(CppWriter& w, const std::function<void(CppWriter&)>& interface) {
  w.open("class Drive {");
  w.access(" public:");
  w.line("static constexpr int kStateSize = " + std::to_string(p_.stateSize) + ";");
  w.line("static constexpr int kCoordinates = " + std::to_string(p_.coordinateCount) + ";");
  w.line("using State = Eigen::Matrix<double, kStateSize, 1>;");
  interface(w);
  w.line();
  // The state, guards and outputs by name.
  std::vector<const eq::Slot*> states(static_cast<std::size_t>(p_.stateSize), nullptr);
  for (const eq::Slot& s : p_.slots)
    if (s.storage == eq::Storage::State) states[static_cast<std::size_t>(s.stateIndex)] = &s;
  w.comment("The state: " + stateLayout(p_) + ".");
  w.open("enum StateSlot : int {");
  for (const eq::Slot* s : states) w.line(s->name + ",  // " + s->unit);
  w.close("};");
  w.open("enum GuardSlot : int {");
  for (const eq::Guard& g : p_.guards) w.line(g.name + ",");
  w.line("kGuardCount");
  w.close("};");
  w.open("enum OutputSlot : int {  // in the order of outputColumns()");
  for (const std::string& name : p_.outputNames) w.line(name + ",");
  w.close("};");
  w.line();

  // Constructor: the constants that are no literal types.
  std::vector<const eq::Statement*> members;
  for (const eq::Statement& s : p_.constants.statements)
    if (p_.slot(s.target).type == eq::Type::Spline) members.push_back(&s);
  if (members.empty()) {
    w.line("Drive() {}");
  } else {
    w.open("Drive() {");
    for (const eq::Statement* s : members) assignment(w, p_.slot(s->target).name, "=", s->value);
    w.close();
  }
  w.line();
  // Where the elements are declared, and what each coordinate's equation
  // balances there (for the messages of the static equilibrium).
  w.line("rt::SourceTable sources() const { return " + name(p_.sources) + "; }");
  w.open("std::string coordinateName(int i) const {");
  w.open("static constexpr std::array<std::string_view, kCoordinates> names = {", 4);
  for (const std::string& n : p_.coordinateNames) w.line(quoted(n) + ",");
  w.close("};");
  std::vector<std::string> elements;
  for (const int e : p_.coordinateSources) elements.push_back(std::to_string(e));
  w.list("static constexpr std::array<int, kCoordinates> elements = {", elements, "};");
  w.line("const std::size_t k = static_cast<std::size_t>(i);");
  w.line("return std::string(names[k]) + \" (\" + rt::where(" + name(p_.sources) +
         ", elements[k]) + \")\";");
  w.close();
  w.line();

  w.open("void setOperatingPoint(double crankSpeed) {");
  w.line("crankSpeed_ = crankSpeed;");
  block(w, p_.operatingPoint);
  w.close();
  w.comment("Switches static_ on or off.");
  w.line("void setStaticMode(bool on) { static_ = on; }");
  if (p_.uniformCrank >= 0) {
    w.comment("Switches " + name(p_.uniformCrank) +
              " on or off (an analysis with the crank turning uniformly).");
    w.line("void setUniformCrank(bool on) { " + name(p_.uniformCrank) + " = on; }");
  }
  w.line();

  w.comment("Equations of motion.");
  w.open("void rhs(double t, const State& y, State& dy) const {");
  block(w, p_.rhs);
  w.close();
  w.line();

  w.comment("Events: each guard is >= 0 while its mode holds.");
  w.line("int guardCount() const { return kGuardCount; }");
  w.open("void guards(double t, const State& y, double* g) const {");
  w.line("const Kinematics k = kinematics(t, y);");
  for (const eq::Guard& g : p_.guards) assignment(w, "g[" + g.name + "]", "=", g.value);
  w.close();
  w.open("std::string guardName(int g) const {");
  w.open("switch (g) {");
  for (const eq::Guard& g : p_.guards) {
    w.line("case " + g.name + ":");
    w.indent();
    indent_ = w.column();
    w.line("return " + laidOut(g.label, w.column() + 7, 1) + ";");
    w.outdent();
  }
  w.close();
  w.line("return \"guard \" + std::to_string(g);");
  w.close();
  if (!p_.guards.empty()) {
    // Where each guard's element is declared (a chattering guard is named
    // there; -1: a span's, named by its route).
    w.comment("Where each guard's element is declared (-1: not in the source table).");
    w.open("std::string guardPlace(int g) const {");
    std::vector<std::string> elements;
    for (const int e : p_.guardSources) elements.push_back(std::to_string(e));
    w.list("static constexpr std::array<int, kGuardCount> elements = {", elements, "};");
    w.line("return rt::where(" + name(p_.sources) + ", elements[static_cast<std::size_t>(g)]);");
    w.close();
  }
  w.line("void switchModes(const std::vector<int>& fired, [[maybe_unused]] double t,");
  w.line("                 [[maybe_unused]] State& y) {");
  w.indent();
  if (p_.halt >= 0) w.line(name(p_.halt) + ".clear();  // says whether a switch ends the run");
  w.open("for (const int g : fired) {");
  w.open("switch (g) {");
  for (const eq::Guard& g : p_.guards) {
    // A switch that declares (a Compute, a Local) is a scope of its own.
    bool declares = false;
    for (const eq::Statement& st : g.onSwitch.statements)
      declares =
          declares || st.kind == eq::Statement::Kind::Compute ||
          (st.kind == eq::Statement::Kind::Set && p_.slot(st.target).storage == eq::Storage::Local);
    const std::string label = "case " + g.name + ":";
    const std::string halts = g.halts ? "  // the simulation ends" : "";
    if (declares) {
      w.open(label + " {" + halts);
      block(w, g.onSwitch);
      w.line("break;");
      w.close();
    } else {
      w.line(label + halts);
      w.indent();
      block(w, g.onSwitch);
      w.line("break;");
      w.outdent();
    }
  }
  w.close();
  w.close();
  block(w, p_.afterSwitch);
  w.outdent();
  w.line("}");
  w.open("void resetModes([[maybe_unused]] double t, [[maybe_unused]] const State& y) {");
  block(w, p_.reset);
  w.close();
  if (p_.halt >= 0) {
    w.comment("Set when a guard ends the simulation (hybrid.hpp).");
    w.line("std::string haltReason() const { return " + name(p_.halt) + "; }");
  }
  w.line();
  w.comment("Outputs, in the order of outputColumns() (SI units).");
  w.open("void outputs(double t, const State& y, double* out) const {");
  block(w, p_.outputs);
  w.close();
  w.line();
  w.comment("Energy of the deviation motion, and the power taken and not stored.");
  w.open("double energy(double t, const State& y) const {");
  block(w, p_.energy);
  w.line("return " + name(p_.energy.result) + ";");
  w.close();
  w.open("double dissipatedPower(double t, const State& y) const {");
  block(w, p_.dissipation);
  w.line("return " + name(p_.dissipation.result) + ";");
  w.close();
  w.line();
  w.comment("Why the state is not a position the drive can take; empty when it is one.");
  w.line("std::string infeasibility([[maybe_unused]] double t,");
  w.line("                          [[maybe_unused]] const State& y) const {");
  w.indent();
  block(w, p_.infeasibility);
  w.line("return {};");
  w.outdent();
  w.line("}");
  w.line();

  // The kinematics: what every function starts from.
  w.access(" private:");
  w.open("struct Kinematics {");
  for (const eq::Slot& s : p_.slots)
    if (s.storage == eq::Storage::Kinematic)
      w.line(typeName(s.type, std::stoul(listSize(static_cast<eq::SlotId>(&s - p_.slots.data())))) +
             " " + s.name + ";" + (s.unit.empty() ? "" : "  // " + s.unit));
  w.close("};");
  w.line();
  w.open("Kinematics kinematics([[maybe_unused]] double t, const State& y) const {");
  w.line("Kinematics k;");
  bool computed = true;
  for (const eq::Statement& s : p_.kinematics.statements) {
    const eq::Slot& slot = p_.slot(s.target);
    if (!slot.comment.empty()) w.comment(slot.comment);
    statement(w, s, computed);
  }
  w.line("return k;");
  w.close();
  w.line();

  // Members: the operating point, the modes, the constants of no literal type.
  for (const eq::Slot& s : p_.slots) {
    const eq::SlotId id = static_cast<eq::SlotId>(&s - p_.slots.data());
    switch (s.storage) {
      case eq::Storage::Parameter:
        if (!s.comment.empty()) w.comment(s.comment);
        w.line(typeName(s.type, std::stoul(listSize(id))) + " " + s.name +
               (s.type == eq::Type::Flag ? " = false" : "{}") + ";");
        break;
      case eq::Storage::Mode:
        w.line(typeName(s.type, 0) + " " + s.name +
               (!eq::enumerators(s.type).empty() ? " = " + eq::enumerators(s.type).front()
                : s.type == eq::Type::Text       ? ""
                                                 : "{}") +
               ";");
        break;
      case eq::Storage::Constant:
        if (s.type == eq::Type::Spline) w.line(typeName(s.type, 0) + " " + s.name + ";");
        break;
      default:
        break;
    }
  }
  w.close("};");
  w.line();
}

}  // namespace beltc::codegen

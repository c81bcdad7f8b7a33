#include "compiler/equations.hpp"

#include <sstream>

#include "beltc/runtime/format.hpp"

namespace beltc::eq {

namespace {

class TextPrinter {
 public:
  explicit TextPrinter(const Program& p) : p_(p) {}

  std::string run() {
    out_ << "equations of drive " << p_.name << " (" << p_.stateSize << " states, "
         << p_.coordinateCount << " coordinates, " << p_.guards.size() << " guards, "
         << p_.columns.size() << " outputs)\n";
    declarations();
    block("constants", p_.constants);
    block("operating point (from crankSpeed_)", p_.operatingPoint);
    block("kinematics", p_.kinematics);
    block("rhs", p_.rhs);
    out_ << "\nguards\n";
    for (const Guard& g : p_.guards) {
      out_ << "  " << g.name << " = " << expression(g.value) << (g.halts ? "  (halts)" : "")
           << "\n    label " << expression(g.label) << "\n";
      for (const Statement& s : g.onSwitch.statements) out_ << "    on switch: " << line(s) << "\n";
    }
    block("after the switches", p_.afterSwitch);
    block("reset", p_.reset);
    block("outputs", p_.outputs);
    block("energy", p_.energy);
    block("dissipated power", p_.dissipation);
    block("infeasibility", p_.infeasibility);
    return out_.str();
  }

 private:
  static const char* storageName(Storage s) {
    switch (s) {
      case Storage::Constant:
        return "constant";
      case Storage::Parameter:
        return "parameter";
      case Storage::Time:
        return "time";
      case Storage::State:
        return "state";
      case Storage::Mode:
        return "mode";
      case Storage::Kinematic:
        return "kinematic";
      case Storage::Local:
        return "local";
    }
    return "?";
  }

  void declarations() {
    out_ << "\nslots (storage, type, unit, what)\n";
    for (const Slot& s : p_.slots) {
      if (s.storage == Storage::Constant || s.storage == Storage::Kinematic ||
          s.storage == Storage::Local)
        continue;  // declared where they are set
      out_ << "  " << storageName(s.storage) << " " << s.name;
      if (s.storage == Storage::State) out_ << " [" << s.stateIndex << "]";
      out_ << ": " << typeName(s.type) << (s.unit.empty() ? "" : ", " + s.unit)
           << (s.comment.empty() ? "" : ": " + s.comment) << "\n";
    }
  }

  static std::string typeName(Type t) {
    std::string name = spelling(t);
    if (name.starts_with("rt::")) name = name.substr(4);
    return isList(t) ? "list of " + name : name;
  }

  std::string literal(const Node& n) const {
    switch (n.type) {
      case Type::Real:
        return rt::roundTrip(n.number);
      case Type::Integer:
        return std::to_string(static_cast<int>(n.number));
      case Type::Flag:
        return n.number != 0 ? "true" : "false";
      case Type::Text: {
        std::string q = "\"";
        for (const char c : n.text) q += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
        return q + "\"";
      }
      default: {
        std::string e = enumerators(n.type).at(static_cast<std::size_t>(n.number));
        return e.substr(e.rfind(':') + 1);
      }
    }
  }

  int precedence(NodeId id) const {
    const Node& n = p_.node(id);
    if (n.kind == Node::Kind::Select) return 1;
    if (n.kind != Node::Kind::Call || info(n.kernel).form != Form::Infix) return 9;
    const std::string op = info(n.kernel).text;
    return op == "*" || op == "/" ? 5 : 4;
  }

  std::string operand(NodeId id, int minimum) const {
    const std::string text = expression(id);
    return precedence(id) < minimum ? "(" + text + ")" : text;
  }

  std::string expression(NodeId id) const {
    const Node& n = p_.node(id);
    std::string args;
    const auto list = [&](std::size_t from) {
      std::string text;
      for (std::size_t i = from; i < n.args.size(); ++i)
        text += (i > from ? ", " : "") + expression(n.args[i]);
      return text;
    };
    switch (n.kind) {
      case Node::Kind::Literal:
        return literal(n);
      case Node::Kind::Slot:
        return p_.slot(n.slot).name;
      case Node::Kind::Select:
        return operand(n.args[0], 2) + " ? " + operand(n.args[1], 2) + " : " +
               operand(n.args[2], 1);
      case Node::Kind::List:
        return "[" + list(0) + "]";
      case Node::Kind::Call:
        break;
    }
    const KernelInfo& k = info(n.kernel);
    switch (k.form) {
      case Form::Infix: {
        const int own = precedence(id);
        return operand(n.args[0], own) + " " + k.text + " " + operand(n.args[1], own + 1);
      }
      case Form::Member:
        return operand(n.args[0], 9) + "." + k.text;
      case Form::Method:
        return operand(n.args[0], 9) + "." + k.text + "(" + list(1) + ")";
      case Form::Call:
      case Form::Aggregate:
        return std::string(k.name) + "(" + list(0) + ")";
    }
    return {};
  }

  std::string line(const Statement& s) const {
    switch (s.kind) {
      case Statement::Kind::Set: {
        const Slot& slot = p_.slot(s.target);
        std::string head = slot.name;
        if (slot.storage == Storage::Constant || slot.storage == Storage::Kinematic ||
            slot.storage == Storage::Local)
          head += ": " + typeName(slot.type) + (slot.unit.empty() ? "" : " [" + slot.unit + "]");
        return head + " = " + expression(s.value);
      }
      case Statement::Kind::Accumulate:
        return p_.slot(s.target).name + " += " + expression(s.value);
      case Statement::Kind::Derivative:
        return "d/dt " + p_.slot(s.target).name + " = " + expression(s.value);
      case Statement::Kind::Compute:
        return "compute the kinematics";
      case Statement::Kind::ReturnIfAny:
        return "return if not empty: " + expression(s.value);
      case Statement::Kind::Output: {
        const rt::OutputColumn& c = p_.columns[static_cast<std::size_t>(s.target)];
        return "out " + std::to_string(s.target) + " " + c.name + " [" + c.unit +
               "] = " + expression(s.value);
      }
    }
    return {};
  }

  void block(const char* title, const Block& b) {
    out_ << "\n" << title;
    if (b.result >= 0) out_ << " (returns " << p_.slot(b.result).name << ")";
    out_ << "\n";
    for (const Statement& s : b.statements) out_ << "  " << line(s) << "\n";
  }

  const Program& p_;
  std::ostringstream out_;
};

}  // namespace

std::string print(const Program& program) {
  return TextPrinter(program).run();
}

}  // namespace beltc::eq

// Where the drive file declares each element, for run-time messages that
// name the element and its file:line:col as the checker's do (a halt, a
// solver failure, an infeasible operating point). A generated program holds
// the table as data: each entry's line counted from the previous entry's, so
// that a line added above an element changes one entry of the generated code.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace beltc::rt {

struct SourcePosition {
  std::string_view element;  // "tensioner Tensioner"
  int lineDelta;             // its line less the previous entry's (the first: its line)
  int column;
};

struct SourceTable {
  std::string_view file;
  std::span<const SourcePosition> positions;
};

// "reference.belt:24:13" for entry `element` (empty for -1 or no table).
inline std::string where(const SourceTable& table, int element) {
  if (element < 0 || static_cast<std::size_t>(element) >= table.positions.size()) return {};
  int line = 0;
  for (int i = 0; i <= element; ++i) line += table.positions[static_cast<std::size_t>(i)].lineDelta;
  return std::string(table.file) + ":" + std::to_string(line) + ":" +
         std::to_string(table.positions[static_cast<std::size_t>(element)].column);
}

// The message, after where its element is declared ("reference.belt:24:13:
// ..."); an empty message stays empty (nothing happened).
inline std::string located(const SourceTable& table, int element, std::string_view message) {
  const std::string at = where(table, element);
  if (message.empty() || at.empty()) return std::string(message);
  return at + ": " + std::string(message);
}

}  // namespace beltc::rt

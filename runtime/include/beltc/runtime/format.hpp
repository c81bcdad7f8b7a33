// Number formatting shared by the code generator, the IR printer and the CSV
// writer: the shortest text that reads back as the same double.
#pragma once

#include <charconv>
#include <string>

namespace beltc::rt {

inline std::string roundTrip(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Three significant digits, for sizes in messages ("within 3e-09 s").
inline std::string formatShort(double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 3);
  return std::string(buffer, result.ptr);
}

// Rounded to a whole number ("-1713"), or in three digits where that would
// not fit ("1e+300"), for messages.
inline std::string formatWhole(double value) {
  if (!(value > -1e15 && value < 1e15)) return formatShort(value);
  const long long whole = static_cast<long long>(value < 0 ? value - 0.5 : value + 0.5);
  return std::to_string(whole);
}

}  // namespace beltc::rt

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

// Three (or `digits`) significant digits, for sizes in messages ("within
// 3e-09 s", "at t = 0.0447078 s").
inline std::string formatShort(double value, int digits = 3) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

// Rounded to a whole number ("-1713"), or in three digits where that would
// not fit ("1e+300"), for messages.
inline std::string formatWhole(double value) {
  if (!(value > -1e15 && value < 1e15)) return formatShort(value);
  const long long whole = static_cast<long long>(value < 0 ? value - 0.5 : value + 0.5);
  return std::to_string(whole);
}

// An angular speed in rad/s as whole rpm, and an angle in rad as whole
// degrees, for messages.
inline std::string formatRpm(double radiansPerSecond) {
  return formatWhole(radiansPerSecond * 30 / 3.14159265358979323846);
}
inline std::string formatDegrees(double radians) {
  return formatWhole(radians * 180 / 3.14159265358979323846);
}

}  // namespace beltc::rt

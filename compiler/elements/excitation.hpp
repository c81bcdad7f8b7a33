// An excitation's record in the model IR (compiler/ir.hpp): engine orders
// or one measured cycle. Its checks: excitation.cpp; its equations:
// excitation_equations.cpp.
#pragma once

#include <string>
#include <vector>

#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

struct Harmonic {
  double order = 0;          // engine order (multiples of the crank speed)
  SpeedDependent amplitude;  // rad, peak
  SpeedDependent phase;      // rad
  Location location;
};

struct TimeSeries {
  enum class Abscissa { Time, CrankAngle };
  enum class Ordinate { Angle, Speed };
  std::string file;  // as written, relative to the drive file
  std::string fileHash;
  Abscissa abscissa = Abscissa::Time;
  Ordinate ordinate = Ordinate::Angle;
  // One engine cycle, converted to the nominal crank angle in [0, cycle) and
  // the crank angle deviation from uniform rotation in rad (a speed series is
  // integrated when the file is read).
  std::vector<double> crankAngle;
  std::vector<double> deviation;
  double measuredSpeed = 0;  // rad/s, for a series over time (the speed it was measured at)
  Location location;
};

struct Excitation {
  enum class Kind { Orders, TimeSeries };
  std::string name;
  Location location;
  Kind kind = Kind::Orders;
  int strokes = 4;  // two- or four-stroke engine: one cycle is strokes/2 crank revolutions
  std::vector<Harmonic> harmonics;
  TimeSeries series;
};

}  // namespace beltc::ir

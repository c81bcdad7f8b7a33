// The linear modes of a drive (docs/modes.md): at each operating point of
// its analyses, the equations of motion linearised about the static
// equilibrium (the interpreter's model, its exact Jacobian:
// InterpretedModel::jacobian), their natural frequencies, damping ratios and
// mode shapes; two sets, the tensioner arms free (friction does not hold
// them) and stuck (each arm held where it is, as a fixed idler). Over an
// analysis's speeds, the Campbell diagram and the engine speeds at which an
// order of the crank's excitation meets a mode.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "compiler/ir.hpp"

namespace beltc::design {

// One coordinate's part in a mode: its amplitude over that of the
// coordinate that moves most (1), signed (a coordinate in phase with it
// positive, in anti-phase negative: the real part of the normalised
// eigenvector, whose imaginary parts a lightly damped drive keeps small).
struct ModeShareOfBody {
  std::string element;     // "Alternator"
  std::string coordinate;  // "rotation", "arm angle"
  double amplitude = 0;
};

struct Mode {
  double frequency = 0;                // Hz, the natural frequency |lambda| / 2 pi
  double dampingRatio = 0;             // -Re lambda / |lambda|
  std::vector<ModeShareOfBody> shape;  // coordinate order (the state layout's)
};

struct ModeSet {
  std::vector<Mode> modes;  // oscillating ones, rising frequency
  // The real eigenvalues (1/s, negative: decaying without oscillation), of
  // an overdamped or undamped-free motion (0: a body no spring holds).
  std::vector<double> decayRates;
};

struct OperatingPointModes {
  std::string analysis;
  double crankSpeed = 0;  // rad/s
  bool solved = false;    // the static equilibrium was found
  std::string problem;    // why not, when not
  ModeSet free, stuck;    // stuck: empty without tensioners
};

// Where engine order k of the excitation meets a mode, k n / 60 = f(n),
// between two operating points of an analysis (f linear in between, the
// mode followed from one to the next by its shape: matchModes): within the
// speeds it covers, none for an analysis of one speed.
struct Resonance {
  std::string analysis;
  std::string set;  // "free" or "stuck"
  int mode = 0;     // 1-based, in rising frequency
  double order = 0;
  double crankSpeed = 0;  // rad/s
  double frequency = 0;   // Hz
};

struct DriveModes {
  std::string name, sourceFile, sourceHash;
  std::vector<double> orders;  // of the crank's excitation (none: uniform rotation)
  bool hasTensioners = false;
  std::vector<OperatingPointModes> points;
  std::vector<Resonance> resonances;
};

// Which mode of `next` (the modes at the next operating point) each of
// `modes` is, by its shape: the modal assurance criterion
// MAC = (a . b)^2 / (|a|^2 |b|^2) of the two shapes, the pairs with the
// largest first, each mode taken once; -1 where no mode left has a MAC of
// 0.8 or more with it.
std::vector<int> matchModes(const std::vector<Mode>& modes, const std::vector<Mode>& next);

// The modes at every operating point of the model's analyses (a drive with
// a belt: not a rig-only model), or of those `include` takes.
DriveModes modesOf(const ir::Model& model,
                   const std::function<bool(const ir::Analysis&)>& include = nullptr);

// As the terminal shows it; modes.csv (one figure per row), campbell.csv
// (frequency over engine speed) and modes.json (docs/modes.md).
std::string modesTable(const DriveModes& modes);
std::string modesCsv(const DriveModes& modes);
std::string campbellCsv(const DriveModes& modes);
std::string modesJson(const DriveModes& modes, std::string_view version);
// The three files by name (rt::kModesFiles) with their texts.
std::vector<std::pair<std::string, std::string>> modesFiles(const DriveModes& modes,
                                                            std::string_view version);

}  // namespace beltc::design

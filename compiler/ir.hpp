// The model IR: what the checker and lowering produce, and what the code
// generator and the interpreter consume. Plain data: SI numbers only, resolved
// references (indices), the nominal geometry, the state layout and the
// analyses. No behaviour beyond printing itself (ir_print.cpp). Each kind's
// record is its module's (compiler/elements/KIND.hpp); the model holds them.
#pragma once

#include <string>
#include <vector>

#include "compiler/elements/analysis.hpp"
#include "compiler/elements/belt.hpp"
#include "compiler/elements/excitation.hpp"
#include "compiler/elements/pulley.hpp"
#include "compiler/elements/rig.hpp"
#include "compiler/elements/rotor.hpp"
#include "compiler/elements/span.hpp"
#include "compiler/elements/tensioner.hpp"
#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

struct StateEntry {
  int index = 0;
  std::string element;     // "Alt"
  std::string coordinate;  // "rotation", "rotation rate"
  std::string unit;        // "rad", "rad/s"
};

struct Model {
  std::string name;
  std::string sourceFile;  // as given on the command line
  std::string sourceHash;  // of the drive file's text
  // What determines the results: beltc's version, the drive file and its
  // time series (a run resumes only results of the same identity).
  std::string identity;
  std::string resultsName;  // the default output directory is results/<this>
  Belt belt;
  std::vector<Pulley> pulleys;        // declaration order
  std::vector<Tensioner> tensioners;  // declaration order
  std::vector<Rotor> rotors;          // declaration order
  std::vector<Coupling> couplings;    // springs and clutches, declaration order
  std::vector<Excitation> excitations;
  std::vector<Analysis> analyses;
  std::vector<Rig> rigs;
  // A file with rigs and tensioners only (no belt, pulleys or route).
  bool rigOnly = false;
  // The crank pulley: the belt's pulley the engine turns, at the engine
  // speed (the belt speed is its radius times that). The driven pulley, or
  // the pulley a driven rotor's chain of couplings reaches (a crank
  // damper's belt pulley, on its rubber on the crank's hub).
  int crank = -1;
  Body driven;          // the body the excitation prescribes: the crank pulley or the hub
  int excitation = -1;  // index into excitations, -1: uniform rotation
  // Lowering:
  std::vector<int> route;      // pulley indices in the order the belt travels
  std::vector<Span> spans;     // spans[k] leaves route[k]
  int loopSense = 0;           // +1: the belt circulates counter-clockwise, -1 clockwise
  double cycleAngle = 0;       // crank rotation per engine cycle, rad (4*pi for four-stroke)
  int coordinateCount = 0;     // second-order coordinates q (pulley rotations, arm angles, rotors)
  int internalStateCount = 0;  // first-order internal states z (hydraulic dampers)
  std::vector<StateEntry> stateLayout;  // the state is [q, dq/dt, z]
};

// Whether the excitation prescribes a body's rotation (the crank, or the
// crank's hub).
inline bool prescribed(const Model& m, const Body& b) {
  return b.kind == Body::Kind::Pulley ? m.pulleys[static_cast<std::size_t>(b.index)].prescribed
                                      : m.rotors[static_cast<std::size_t>(b.index)].prescribed;
}

// A body's inertia and load (a free one's).
inline double inertiaOf(const Model& m, const Body& b) {
  return b.kind == Body::Kind::Pulley ? m.pulleys[static_cast<std::size_t>(b.index)].inertia
                                      : m.rotors[static_cast<std::size_t>(b.index)].inertia;
}
inline const LoadTorque& loadOf(const Model& m, const Body& b) {
  return b.kind == Body::Kind::Pulley ? m.pulleys[static_cast<std::size_t>(b.index)].load
                                      : m.rotors[static_cast<std::size_t>(b.index)].load;
}

// The name of a body a coupling joins.
inline const std::string& nameOf(const Model& m, const Body& b) {
  return b.kind == Body::Kind::Pulley ? m.pulleys[static_cast<std::size_t>(b.index)].name
                                      : m.rotors[static_cast<std::size_t>(b.index)].name;
}

// The model as text; without `positions`, nothing of where the drive file
// says it (no lines, no source hash): what the results depend on.
std::string print(const Model& model, bool positions = true);

}  // namespace beltc::ir

// The tensioner test rig (paper §4, Fig. 6): the tensioner on its own, its
// pulley moved sinusoidally along an axis at a given amplitude and frequency,
// the force it exerts along the axis recorded over the displacement -- the
// mapping against which tensioner parameters are identified. Runtime code
// driven by data: the generated program and the interpreter run the same.
#pragma once

#include <string>
#include <vector>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/tensioner.hpp"

namespace beltc::rt {

struct RigSpec {
  std::string name;
  TensionerParameters tensioner;
  double direction = 0;             // rad, the axis: where the tensioner presses its pulley
  std::vector<double> amplitudes;   // m
  std::vector<double> frequencies;  // Hz
  double settlePeriods = 2, recordPeriods = 1;
  int samplesPerPeriod = 200;
  double relativeTolerance = 1e-8, absoluteTolerance = 1e-6;
};

// The prescribed motion: the pulley centre at s = A sin(omega t) along the
// axis from its nominal position, and the arm angle that puts it there,
// L cos(angle - axis) = L cos(nominal - axis) + s, with its derivatives.
struct RigMotion {
  double displacement;  // s, m
  double angle, rate, acceleration;
  double leverage;  // d s / d angle, m/rad
};
RigMotion rigMotion(const TensionerParameters& t, double direction, double amplitude, double omega,
                    double time);

// The tensioner at one instant of the motion.
struct RigForces {
  double force;           // N along the axis, from the tensioner onto the pulley
  double strutForce;      // hydraulic: the strut's spring and damper force
  double hydraulicForce;  // hydraulic: F_h
  ArmMode mode;           // mechanical: stuck at a reversal, else sliding
};
RigForces rigForces(const TensionerParameters& t, const RigMotion& m, ValveMode valve,
                    double hydraulicForce);

// One test condition.
struct RigResult {
  bool ok = true;
  std::string message;
  double forceMin = 0, forceMax = 0;
  double loopWork = 0;  // J per period: the work the rig does on the tensioner
  double strutForceMax = 0;
  bool interrupted = false;  // the run was asked to stop (interrupt.hpp)
};

// One test condition of a rig, and the file of its loop:
// "<rig>-<amplitude>mm-<frequency>Hz.csv".
struct RigCondition {
  const RigSpec* rig;
  double amplitude, frequency;
  std::string file;
};
// The conditions of every rig (or only of `onlyRig`), in order.
std::vector<RigCondition> rigConditions(const std::vector<RigSpec>& rigs,
                                        const std::string& onlyRig);

// Runs every condition (amplitude x frequency) of every rig; writes
// DIR/<rig>-<amplitude>mm-<frequency>Hz.csv (the loop) and DIR/rigs.csv (a
// row per condition). Returns 0 if all succeeded, 2 if some failed, 1 if the
// files cannot be written, 128 + the signal if the run was asked to stop.
int runRigs(const std::string& driveName, const std::vector<RigSpec>& rigs,
            const RunOptions& options, ResultsDirectory& directory);

}  // namespace beltc::rt

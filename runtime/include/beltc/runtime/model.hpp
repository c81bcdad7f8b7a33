// What a drive model offers the runtime. The generated code (one class per
// drive, fixed sizes) and the interpreter (dynamic sizes, built from the IR)
// both provide it; the analyses, integrators and output are written once
// against it.
#pragma once

#include <array>
#include <concepts>
#include <string>
#include <string_view>
#include <vector>

namespace beltc::rt {

enum class IntegratorKind { DormandPrince, BulirschStoer, Cvode };

// Its name in the drive file (`integrator = dopri5`).
inline const char* integratorName(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::DormandPrince: return "dopri5";
    case IntegratorKind::BulirschStoer: return "bulirsch_stoer";
    case IntegratorKind::Cvode: return "cvode";
  }
  return "?";
}

// Which integrators a model type needs. A generated model declares
// `static constexpr IntegratorSet kIntegrators` with the ones its analyses
// name, so that its program compiles only those; others get all three.
struct IntegratorSet {
  bool dormandPrince = true;
  bool bulirschStoer = true;
  bool cvode = true;
};

template <class M>
constexpr IntegratorSet integratorsOf() {
  if constexpr (requires { M::kIntegrators; })
    return M::kIntegrators;
  else
    return {};
}

// Above this crank speed no engine runs (road engines reach about 9 000 rpm,
// racing engines 20 000 rpm): an operating point there gets a warning.
inline constexpr double kFastestEngine = 20000 * 3.14159265358979323846 / 30;  // rad/s

// One analysis of the drive file: operating points run one after another.
struct AnalysisSpec {
  std::string name;
  std::vector<double> speeds;  // crank speeds, rad/s
  double settle = 0;           // engine cycles or seconds, see settleInCycles
  bool settleInCycles = true;
  double record = 1;
  bool recordInCycles = true;
  double outputInterval = 1e-4;  // s
  IntegratorKind integrator = IntegratorKind::DormandPrince;
  double relativeTolerance = 1e-6;
  double absoluteTolerance = 1e-8;
  bool uniformCrank = false;  // the crank turns uniformly (`excitation = none`)
  // Its linear modes are written beside the summary (`modes = true`): by
  // beltc run and sim, from the interpreter's linearisation (docs/modes.md);
  // the program lists their files in the results directory's manifest.
  bool modes = false;
  int source = -1;  // its entry in the model's sources() (sources.hpp), for messages
};

// The files of the linear modes of the analyses with `modes` (docs/modes.md).
inline constexpr std::array<std::string_view, 3> kModesFiles = {"modes.csv", "campbell.csv",
                                                                 "modes.json"};

// How an output quantity is summarised per operating point (summary.csv).
enum class Statistic {
  None,           // time series only
  MinMeanMax,     // span forces
  MinMax,         // hub loads, strut forces
  Irregularity,   // pulley speeds: mean and (max - min) / mean
  MeanAmplitude,  // arm angles: mean and (max - min) / 2
  Amplitude,      // pulley displacements: (max - min) / 2
  Fraction,       // 0/1 indicators (an arm locked): the fraction of time, in %
};

struct OutputColumn {
  std::string name;  // "Crank->Alt.force"
  std::string unit;  // "N"
  double scale;      // SI value * scale = value in `unit`
  Statistic statistic;
  // The warning when the column is 0 over the whole recording (a span that
  // never carries force, a hub the belt never loads); empty for none.
  std::string whenZeroThroughout = {};
  // The warning when the column falls below 1 in the recording (a pulley's
  // slip margin), its least value in place of "{least}"; empty for none.
  std::string whenBelowOne = {};
  // The warning when the column is not 0 throughout (a pulley that slips),
  // the time it is not, in %, in place of "{fraction}"; empty for none.
  std::string whenNotZero = {};
};

// The model interface. State is Eigen::Matrix<double, N, 1> (generated) or
// Eigen::VectorXd (interpreter); the state is [q, dq/dt] with q the
// coordinateCount() generalised coordinates.
template <class M>
concept DriveModel = requires(M m, const M cm, double t, const typename M::State& y,
                              typename M::State& dy, typename M::State& ym, double* values,
                              const std::vector<int>& fired) {
  { cm.name() } -> std::convertible_to<std::string_view>;
  { cm.stateSize() } -> std::convertible_to<int>;
  { cm.coordinateCount() } -> std::convertible_to<int>;
  { cm.cycleAngle() } -> std::convertible_to<double>;  // crank rotation per engine cycle
  m.setOperatingPoint(t);                              // crank speed in rad/s
  m.setStaticMode(true);  // mean loads, crank frozen at its t = 0 position
  cm.rhs(t, y, dy);
  { cm.guardCount() } -> std::convertible_to<int>;
  cm.guards(t, y, values);
  { cm.guardName(0) } -> std::convertible_to<std::string>;
  m.switchModes(fired, t, ym);
  m.resetModes(t, y);  // modes from the state (at a start)
  { cm.outputColumns() } -> std::convertible_to<const std::vector<OutputColumn>&>;
  cm.outputs(t, y, values);
  { cm.energy(t, y) } -> std::convertible_to<double>;  // of the deviation motion (physics.md §9)
  { cm.dissipatedPower(t, y) } -> std::convertible_to<double>;  // power taken, not stored
  // Why the state is not a position the drive can take (an arm pressed into
  // its stop at an equilibrium, a pulley in another), or empty.
  { cm.infeasibility(t, y) } -> std::convertible_to<std::string>;
};

}  // namespace beltc::rt

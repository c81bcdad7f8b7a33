// The model IR: what the checker and lowering produce, and what the code
// generator and the interpreter consume. Plain data: SI numbers only, resolved
// references (indices), the nominal geometry, the state layout and the
// analyses. No behaviour beyond printing itself (ir_print.cpp).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "compiler/source.hpp"

namespace beltc::ir {

struct Vec2 {
  double x = 0, y = 0;
};

// A table of (key, value) pairs, keys strictly increasing, SI units.
struct Table {
  std::vector<double> keys;
  std::vector<double> values;
};

// A number that is either constant or a table over engine speed.
struct SpeedDependent {
  bool isTable = false;
  double constant = 0;
  Table table;  // keys: crank speed in rad/s
};

struct LoadTorque {
  // In the order of rt::LoadKind.
  enum class Kind { None, Constant, OverTime, OverAngle, OverSpeed };
  Kind kind = Kind::None;
  double constant = 0;  // N*m, opposing the nominal rotation
  // keys: s (OverTime), rad in [0, 2*pi) (OverAngle), rad/s (OverSpeed: the
  // pulley's own absolute speed)
  Table table;
  Location location;
};

enum class Side { Inner, Back };

struct Pulley {
  std::string name;
  Location location;
  Vec2 center;    // m
  double radius;  // m (pitch radius)
  Side side = Side::Inner;
  bool prescribed = false;  // the crank: rotation prescribed by the excitation
  int excitation = -1;      // index into Model::excitations, -1: uniform rotation
  double inertia = 0;       // kg*m^2 (free pulleys)
  LoadTorque load;
  int tensioner = -1;       // the arm it turns on (index into Model::tensioners), -1: fixed centre
  // Lowering:
  int coordinate = -1;     // index of the rotation deviation in the state, -1 if prescribed
  int routePosition = -1;  // position in Model::route
  Location routeLocation;  // where the route names it
  int rotationSense = 0;   // +1 counter-clockwise, -1 clockwise (nominal rotation)
  double wrapAngle = 0;    // rad, nominal layout
};

// A lever turning about a fixed pivot and carrying a pulley at its end
// (physics.md §3 and §4): the mechanical tensioner (torsion spring and
// Coulomb friction) or the hydraulic one (a strut with a preloaded spring and
// an oil damper behind a check valve). Angles are absolute, counter-clockwise
// positive; "into the belt" is the sense of rotation that lengthens the belt
// path.
// The arm's end stops (either kind): the arm angles at which it meets them
// and the Hunt–Crossley contact law (physics.md §3).
struct EndStops {
  double min = 0, max = 0;  // rad, absolute arm angles
  double stiffness = 0;     // N*m/rad
  double damping = 0;       // N*m*s/rad^2 (Hunt-Crossley: per rad of penetration)
  Location location;        // for diagnostics about the stops
};

// The mechanical tensioner's torsion spring and Coulomb friction (physics.md §3).
struct TorsionSpring {
  double torque = 0;             // N*m at the nominal angle, positive into the belt
  double rate = 0;               // N*m/rad
  double frictionLoading = 0;    // N*m, while the arm moves out of the belt
  double frictionUnloading = 0;  // N*m, while it moves into the belt
};

// The hydraulic tensioner's strut, from a point on the arm to a fixed anchor:
// a preloaded spring beside an oil damper behind a check valve (physics.md §4).
struct HydraulicStrut {
  double attachment = 0;    // m from the pivot along the arm
  Vec2 anchor;              // m
  double preload = 0;       // N at the nominal length, pushing the strut apart
  double rate = 0;          // N/m
  double oilStiffness = 0;  // c, N/m (series stiffness of oil and housing)
  double oilDamping = 0;    // d, N*s/m
  double length = 0;        // m, nominal (lowering)
};

struct Tensioner {
  std::string name;
  Location location;
  Vec2 pivot;               // m
  double armLength = 0;     // m, pivot to pulley centre
  double nominalAngle = 0;  // rad, direction pivot -> pulley in the nominal layout
  double armInertia = 0;    // kg*m^2 about the pivot, without the pulley
  double pulleyMass = 0;    // kg, at the arm's end (adds m L^2)
  std::optional<EndStops> stops;
  // What turns the arm into the belt: `type = mechanical` or `hydraulic`.
  std::variant<TorsionSpring, HydraulicStrut> type;
  Location springLocation;  // the spring's or strut's preload, for diagnostics about it

  const TorsionSpring* spring() const { return std::get_if<TorsionSpring>(&type); }
  const HydraulicStrut* strut() const { return std::get_if<HydraulicStrut>(&type); }
  HydraulicStrut* strut() { return std::get_if<HydraulicStrut>(&type); }
  bool hydraulic() const { return strut() != nullptr; }

  // Lowering:
  int pulley = -1;          // the pulley on the arm
  int coordinate = -1;      // index of the arm angle's deviation in the state
  int internalState = -1;   // hydraulic: index of the damper force in the state
  int intoBelt = 0;         // +1 if a counter-clockwise turn presses the pulley into the belt
  // The pulleys the arm's pulley can reach as the arm turns (fixed ones within
  // r + r_o of the circle its centre moves on; another arm's pulley if the
  // two arms can meet, listed by the first of the two tensioners): touching
  // one of them ends the simulation (a contact guard each).
  std::vector<int> contacts;
  // A span and a pulley it is not routed over that the arm can bring
  // together: a span with an end on the arm's pulley and a pulley it can pass
  // through, or a span the arm's pulley can be pressed through (lower.cpp,
  // findClearances). The belt touching the pulley ends the simulation (a
  // clearance guard each).
  struct Clearance {
    int span = -1;
    int pulley = -1;
    int otherTensioner = -1;  // a second arm that moves the span or the pulley too
    bool operator==(const Clearance&) const = default;
  };
  std::vector<Clearance> clearances;
};

// A free span of the belt, from the pulley the belt leaves to the pulley it
// arrives at (physics.md §2). Nominal geometry in the reference layout.
struct Span {
  std::string name;              // "Crank->Alt"
  int from = -1, to = -1;        // pulley indices
  Vec2 leavePoint, arrivePoint;  // tangent points, m
  double length = 0;             // l_0, m
  double direction = 0;          // angle of the span's direction of travel, rad (eq. 1)
  Vec2 unit;                     // its unit vector, as the run-time geometry computes it
  Location location;             // the route entry of `from`
};

struct Belt {
  std::string name;
  Location location;
  double stiffness = 0;      // EA, N (per unit strain)
  double damping = 0;        // DA, N*s (per unit strain rate)
  double massPerLength = 0;  // kg/m
  double tension = 0;        // F_0, N
  double length = 0;         // pitch length of the nominal layout, m (lowering)
};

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

enum class IntegratorKind { DormandPrince, BulirschStoer, Cvode };

// A duration in engine cycles or in seconds.
struct Duration {
  double value = 0;
  bool inCycles = true;
};

struct Analysis {
  std::string name;
  Location location;
  std::vector<double> speeds;  // crank speeds, rad/s
  Location speedLocation;      // where they are given (the closing brace when not)
  Duration settle, record;
  double outputInterval = 1e-4;  // s
  IntegratorKind integrator = IntegratorKind::DormandPrince;
  double relativeTolerance = 1e-6;
  double absoluteTolerance = 1e-8;
};

// The tensioner test rig (paper §4, Fig. 6): the tensioner on its own, its
// pulley moved sinusoidally along an axis, the force over the displacement
// recorded -- one loop per amplitude and frequency.
struct Rig {
  std::string name;
  Location location;
  int tensioner = -1;
  double direction = 0;  // rad: the axis, the sense in which the tensioner presses its pulley
  bool directionGiven = false;
  std::vector<double> amplitudes;   // m, peak displacement of the pulley centre
  std::vector<double> frequencies;  // Hz
  double settlePeriods = 2, recordPeriods = 1;
  int samplesPerPeriod = 200;
  double relativeTolerance = 1e-8, absoluteTolerance = 1e-6;
};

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
  std::vector<Pulley> pulleys;  // declaration order
  std::vector<Tensioner> tensioners;  // declaration order
  std::vector<Excitation> excitations;
  std::vector<Analysis> analyses;
  std::vector<Rig> rigs;
  // A file with rigs and tensioners only (no belt, pulleys or route).
  bool rigOnly = false;
  // Lowering:
  std::vector<int> route;   // pulley indices in the order the belt travels
  std::vector<Span> spans;  // spans[k] leaves route[k]
  int crank = -1;           // index of the prescribed pulley
  int loopSense = 0;        // +1: the belt circulates counter-clockwise, -1 clockwise
  double cycleAngle = 0;    // crank rotation per engine cycle, rad (4*pi for four-stroke)
  int coordinateCount = 0;  // second-order coordinates q (pulley rotations, arm angles)
  int internalStateCount = 0;  // first-order internal states z (hydraulic dampers)
  std::vector<StateEntry> stateLayout;  // the state is [q, dq/dt, z]
};

// The model as text; without `positions`, nothing of where the drive file
// says it (no lines, no source hash): what the results depend on.
std::string print(const Model& model, bool positions = true);

}  // namespace beltc::ir

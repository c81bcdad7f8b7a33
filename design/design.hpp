// The static design of a drive (docs/design.md): at each operating point of
// its analyses, the static equilibrium the runs start from (the interpreter's
// model, rt::staticEquilibrium), laid out as a belt maker's design report
// gives it: the belt's lengths, the spans with their tangent points and
// tensions, the pulleys' wraps, hub loads and slip margins, the arms'
// positions, spring torques and take-up, and whether the design closes.
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "beltc/runtime/geometry.hpp"
#include "compiler/ir.hpp"

namespace beltc::design {

inline constexpr double kDegree = std::numbers::pi / 180;

struct SpanDesign {
  std::string name;
  double length = 0;                  // m, between the tangent points
  rt::Point leavePoint, arrivePoint;  // m, the tangent points
  double tension = 0;                 // N, the span force (with m'v^2)
  double tensionLessCentrifugal = 0;  // N, F - m'v^2: what presses the belt on its pulleys
};

struct PulleyDesign {
  std::string name;
  rt::Point center;         // m
  double wrap = 0;          // rad
  double hubLoad = 0;       // N
  double hubDirection = 0;  // rad, counter-clockwise from +x
  // The effective tension F_t - F_s: the force the pulley passes between
  // belt and shaft (its torque over its pitch radius), N.
  double effectiveTension = 0;
  // The tension ratio it needs, (F_t - m'v^2) / (F_s - m'v^2) (infinite
  // where the slack side carries no more than m'v^2); the capstan limit
  // e^{mu beta} and their ratio, the slip margin (physics.md §6, eq. 13).
  // The torque margin: the effective tension the capstan law lets it pass
  // with its slack side as it is, (F_s - m'v^2)(e^{mu beta} - 1), over the
  // one it passes. Both reach 1 together. Without the belt's friction
  // coefficient (on a back-side pulley, the back's), none of the three.
  double requiredRatio = 1;
  double friction = 0;  // mu on this pulley: its own, or the belt's (its back's on a back side)
  std::optional<double> capstanLimit, slipMargin, torqueMargin;
};

struct TensionerDesign {
  std::string name;
  bool hydraulic = false;
  double angle = 0;  // rad, pivot to pulley, counter-clockwise from +x
  rt::Point center;  // m, the pulley's
  // How far the arm may still turn into the belt (to the free arm: the stop
  // it rests on without a belt) and out of it (to the load stop), rad; none
  // without stops.
  std::optional<double> toFreeArm, toLoadStop;
  double springTorque = 0;  // N*m into the belt (hydraulic: the strut spring's)
  double strutForce = 0;    // N, hydraulic only: the strut spring's push
  double takeUp = 0;        // m of belt length per rad of arm turned into the belt
};

struct OperatingPointDesign {
  std::string analysis;
  double crankSpeed = 0;  // rad/s
  bool uniformCrank = false;
  bool solved = false;  // Newton's method found the equilibrium
  // What keeps the design from closing, each in one sentence: no
  // equilibrium, an arm past its stop, a slack span, a pulley that slips.
  std::vector<std::string> problems;
  double beltSpeed = 0;               // m/s
  double centrifugal = 0;             // m'v^2, N
  double beltLength = 0;              // m, the pitch length of the layout at the equilibrium
  std::vector<SpanDesign> spans;      // route order
  std::vector<PulleyDesign> pulleys;  // route order
  std::vector<TensionerDesign> tensioners;

  bool closes() const { return problems.empty(); }
};

struct DriveDesign {
  std::string name, sourceFile, sourceHash;
  std::string beltName;
  double friction = 0;                // mu, 0: not given
  double backFriction = 0;            // mu of the belt's back, 0: none
  std::optional<double> pitchOffset;  // m, when given
  double nominalLength = 0;           // m, the nominal layout's pitch length
  double freeLength = 0;              // m, the unstretched pitch length
  std::vector<OperatingPointDesign> points;

  bool closes() const;
};

// The design at every operating point of the model's analyses (a drive with
// a belt: not a rig-only model).
DriveDesign designOf(const ir::Model& model);

// As the terminal shows it; as design.csv (one quantity per row) and
// design.json (docs/design.md).
std::string table(const DriveDesign& design);
std::string csv(const DriveDesign& design);
std::string json(const DriveDesign& design, std::string_view version);

}  // namespace beltc::design

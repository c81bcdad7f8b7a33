// What the parts of a drive's equations share: the driver
// (drive_equations.cpp: the belt, its spans, the pulleys and the crank) and
// the elements' own parts (compiler/elements/*_equations.cpp). A
// DriveContext holds the model, the program being built, its builder and
// the slots each element leaves for the others; a DrivePart is a part of the
// equations with the short-hands every part writes them with.
#pragma once

#include <initializer_list>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "compiler/equation_builder.hpp"
#include "compiler/results.hpp"

namespace beltc::eq {

// Output scales: degrees and rpm per SI unit.
inline constexpr double kDegrees = 180 / std::numbers::pi;
inline constexpr double kRpm = 30 / std::numbers::pi;

// A torque a coupling puts on a body: its Kinematic slot, the torque on the
// coupling's driven body; the driving body takes it `against` its rotation.
struct CouplingTorque {
  SlotId torque = -1;
  bool against = false;
  int coupling = -1;  // its index in the model
};

// What a free body (a pulley or a rotor) has: its inertia and load, its
// nominal speed and its state, and the torques of the couplings on it.
struct BodySlots {
  SlotId inertia = -1, load = -1, nominalSpeed = -1;
  SlotId angle = -1, rate = -1;  // the state, if free
  // A load given as power, or (keys, values) of a table over engine speed,
  // and its torque at the operating point.
  SlotId power = -1, pointTorque = -1;
  std::pair<SlotId, SlotId> overEngineSpeed{-1, -1};
  std::vector<CouplingTorque> couplings;
};

struct PulleySlots : BodySlots {
  SlotId radius = -1, signedRadius = -1, center = -1;
  SlotId u = -1, du = -1;
  // The belt's slip on it, if it can slip (set by the slip part): u is then
  // r * rotation + slip.
  SlotId slip = -1;
  // On an arm: the arm's position (rt::ArmPosition) and angle rate, which
  // move the pulley's centre (set by the tensioner's part).
  SlotId armPosition = -1, armRate = -1;
};

struct SpanSlots {
  bool moves = false;
  SlotId parameters = -1, directionX = -1, directionY = -1, reference = -1;
  SlotId mode = -1, partials = -1, stretch = -1, stretchRate = -1, tension = -1;
};

struct DriveContext {
  explicit DriveContext(const ir::Model& m) : model(m), builder(program) {}
  DriveContext(const DriveContext&) = delete;
  DriveContext& operator=(const DriveContext&) = delete;

  const ir::Model& model;
  Program program;
  Builder builder;
  std::vector<PulleySlots> pulleys;     // by the model's pulley index
  std::vector<BodySlots> rotors;        // by the model's rotor index
  std::vector<SpanSlots> spans;         // by the model's span index
  std::vector<SourceElement> elements;  // the source table's entries (sourceTable)
  SlotId beltSpeed = -1;                // the operating point's belt speed, m/s
  SlotId centrifugal = -1;              // its centrifugal tension m' v^2, N
  SlotId crank = -1;                    // the crank's motion (an rt::CrankMotion)
  NodeId crankAcceleration = -1;        // its acceleration, an expression
};

class DrivePart {
 protected:
  explicit DrivePart(DriveContext& c)
      : c_(c), m_(c.model), p_(c.program), b_(c.builder), pulleys_(c.pulleys), spans_(c.spans) {}

  const ir::Pulley& pulley(int i) const { return m_.pulleys[static_cast<std::size_t>(i)]; }
  const ir::Span& span(int i) const { return m_.spans[static_cast<std::size_t>(i)]; }
  std::size_t index(const ir::Pulley& p) const {
    return static_cast<std::size_t>(&p - m_.pulleys.data());
  }
  PulleySlots& slots(const ir::Pulley& p) { return pulleys_[index(p)]; }
  // The span that leaves pulley p, or (arriving) that arrives at it.
  std::size_t spanIndexOf(const ir::Pulley& p, bool arriving) const;

  NodeId ref(SlotId s) { return b_.ref(s); }
  NodeId num(double v) { return b_.number(v); }
  NodeId integer(int v) { return b_.number(v, Type::Integer); }
  NodeId isStatic() { return ref(p_.staticMode); }
  NodeId call(Kernel k, std::initializer_list<NodeId> args) { return b_.call(k, args); }
  // Eq. (6): the span's force, 0 while it is slack.
  NodeId force(std::size_t span);
  // The centre of a pulley: fixed, or where its arm has it.
  NodeId center(const ir::Pulley& p);
  NodeId center(int p) { return center(pulley(p)); }
  // Whether an end of span s moves with an arm.
  bool spanMoves(const ir::Span& s) const {
    return pulley(s.from).tensioner >= 0 || pulley(s.to).tensioner >= 0;
  }
  // The unit vector of a span's belt travel: the current one where an end
  // moves, else the nominal one.
  std::pair<NodeId, NodeId> spanDirection(std::size_t span);
  // A list of numbers.
  NodeId realList(const std::vector<double>& values);
  // A body's load (physics.md §1): its constants (`name`'s), its torque at
  // the operating point where it is a power, and its torque now: a load over
  // the body's own speed at it (in the static equilibrium, with the rates
  // zero, at the nominal speed); the others at the time and the absolute
  // angle, or at their mean in the static equilibrium.
  void loadConstants(const std::string& name, const ir::LoadTorque& load, BodySlots& s);
  void loadAtOperatingPoint(Block& op, const std::string& name, const ir::LoadTorque& load,
                            BodySlots& s);
  NodeId loadNow(const ir::LoadTorque& load, const BodySlots& s);
  // Whether the static equilibrium takes the load at its mean (over time or angle).
  static bool atMean(const ir::LoadTorque& load) {
    return load.kind == ir::LoadTorque::Kind::OverTime ||
           load.kind == ir::LoadTorque::Kind::OverAngle;
  }
  // The belt's torque on a pulley, Q = r (F_leave - F_arrive).
  NodeId beltTorque(const ir::Pulley& p);
  // Q plus the couplings' torques on the body (but coupling `except`'s).
  NodeId withCouplings(NodeId q, const BodySlots& s, int except = -1);
  // 0.5 J w^2, evaluated as ((0.5 J) w) w.
  NodeId kinetic(SlotId inertia, NodeId rate);
  // A message after where its element is declared.
  NodeId located(const Location& element, NodeId message);
  // Which source entry the state's coordinate belongs to.
  void coordinateSource(int coordinate, const Location& location);
  // A guard of the program, in the order the parts add them.
  Guard& guard(std::string name, NodeId value, NodeId label, Location source);
  // The next output column.
  void output(std::string name, std::string unit, double scale, rt::Statistic statistic,
              NodeId value, std::string whenZero = {}, std::string whenBelowOne = {},
              std::string whenNotZero = {});

  DriveContext& c_;
  const ir::Model& m_;
  Program& p_;
  Builder& b_;
  std::vector<PulleySlots>& pulleys_;
  std::vector<SpanSlots>& spans_;
};

// "Crank->Alt" as an identifier: "Crank__Alt".
std::string spanId(const ir::Span& s);

}  // namespace beltc::eq

// A pulley's record in the model IR (compiler/ir.hpp): what its declaration
// says and what lowering adds. Its checks: pulley.cpp; its equations:
// pulley_equations.cpp.
#pragma once

#include <string>
#include <vector>

#include "compiler/elements/belt.hpp"
#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

struct LoadTorque {
  // In the order of rt::LoadKind, then what is a constant torque at each
  // operating point (no rt::LoadKind: the operating point's block computes
  // it): Power, a power taken there, P / (the body's nominal speed);
  // OverEngineSpeed, a torque over the engine speed; PowerOverEngineSpeed,
  // a power over it.
  enum class Kind {
    None,
    Constant,
    OverTime,
    OverAngle,
    OverSpeed,
    Power,
    OverEngineSpeed,
    PowerOverEngineSpeed
  };
  Kind kind = Kind::None;
  double constant = 0;  // N*m, opposing the nominal rotation (Power: W)
  // keys: s (OverTime), rad in [0, 2*pi) (OverAngle), rad/s (OverSpeed: the
  // body's own absolute speed; OverEngineSpeed, PowerOverEngineSpeed: the
  // crank's); values N*m, or W for the powers
  Table table;
  Location location;
};

enum class Side { Inner, Back };

struct Pulley {
  std::string name;
  Location location;
  Vec2 center;    // m
  double radius;  // m (pitch radius)
  // Given by its effective diameter (`effective_diameter`): half of it, m,
  // converted to the pitch radius once the belt's pitch offset is known
  // (pulley::resolved); 0 otherwise.
  double effectiveRadius = 0;
  Location radiusLocation;  // where the radius, diameter or effective diameter is given
  Side side = Side::Inner;
  bool prescribed = false;  // the crank: rotation prescribed by the excitation
  int excitation = -1;      // index into Model::excitations, -1: uniform rotation
  double inertia = 0;       // kg*m^2 (free pulleys)
  LoadTorque load;
  int tensioner = -1;     // the arm it turns on (index into Model::tensioners), -1: fixed centre
  std::string lockedArm;  // the tensioner whose locked arm holds it at its nominal position
  // Its own friction coefficient with the belt (`friction`), 0: the belt's.
  double friction = 0;
  Location frictionLocation;
  // Belt slip by the capstan law (physics.md §6; `slip`, or the belt's):
  // resolved by slip::resolved, with the coefficient it slips at.
  SlipModel slip = SlipModel::Unset;
  Location slipLocation;
  double slipFriction = 0;
  // Lowering:
  int coordinate = -1;     // index of the rotation deviation in the state, -1 if prescribed
  int slipState = -1;      // index of the belt's slip on it in the state, -1 if it cannot slip
  int routePosition = -1;  // position in Model::route
  Location routeLocation;  // where the route names it
  int rotationSense = 0;   // +1 counter-clockwise, -1 clockwise (nominal rotation)
  double wrapAngle = 0;    // rad, nominal layout
};

}  // namespace beltc::ir

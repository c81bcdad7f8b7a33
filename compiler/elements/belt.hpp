// The belt's record in the model IR (compiler/ir.hpp). Its checks: belt.cpp.
#pragma once

#include <optional>
#include <string>

#include "compiler/source.hpp"

namespace beltc::ir {

// How the belt slips on a pulley (physics.md §6; docs/model.md, "Belt
// slip"): not at all, gross slip by the capstan law, or that and creep.
enum class SlipModel { Unset, None, Capstan, Creep };

struct Belt {
  std::string name;
  Location location;
  double stiffness = 0;      // EA, N (per unit strain)
  double damping = 0;        // DA, N*s (per unit strain rate)
  double massPerLength = 0;  // kg/m
  double tension = 0;        // F_0, N (given, or from `length` by the lowering)
  // The unstretched pitch length when the belt is given by its length
  // (`length`, or `effective_length` and `pitch_offset`), m; 0: by `tension`.
  double freeLength = 0;
  Location lengthLocation;
  // How far the pitch line lies outside the effective line on an inner
  // pulley, m (`pitch_offset`), when given.
  std::optional<double> pitchOffset;
  Location pitchOffsetLocation;  // where it is given (valid also when its value is not)
  // The effective friction coefficient between belt and pulley (the wedge
  // of a ribbed belt included), for the slip margins of the design
  // (physics.md §6); 0 when not given.
  double friction = 0;
  // On a back-side pulley the belt's flat back grips (no wedge):
  // `back_friction`, or the wedge taken out of `friction`, mu sin 20 deg (the
  // 40 deg groove of a ribbed belt); 0 when neither is given.
  double backFriction = 0;
  // How its pulleys slip unless one says otherwise (`slip`).
  SlipModel slip = SlipModel::None;
  Location slipLocation;
  // The belt's sense of travel as given (`direction`): +1 counter-clockwise,
  // -1 clockwise, 0 not given (the lowering takes the sense the route
  // closes in, clockwise where both do).
  int direction = 0;
  Location directionLocation;
  double length = 0;  // pitch length of the nominal layout, m (lowering)
};

}  // namespace beltc::ir

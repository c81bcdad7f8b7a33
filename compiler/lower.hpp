// Lowering: the transformation of a checked model into a complete one — the
// nominal geometry of the layout (the sense in which the belt circulates,
// tangent points, span lengths, wrap angles, belt length), the sense in which
// each arm presses its pulley into the belt, the strut lengths, the contacts
// and clearances the arms can close, the rigs' default axes and the state
// layout. It reports only where it cannot go on (no common tangent E601, no
// belt loop E603, an arm that moves its pulley along the belt or a strut
// without length E605); what it finds infeasible in what it has computed is
// said by the feasibility checks (feasibility.hpp), run between its steps.
#pragma once

#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"

namespace beltc {

// Completes a checked model. Returns false (with diagnostics) when the layout
// is not a feasible belt drive.
bool lowerModel(ir::Model& model, Diagnostics& diagnostics);

// The minimum wrap angle below which a warning is given.
inline constexpr double kMinimumWrapDegrees = 5.0;

}  // namespace beltc

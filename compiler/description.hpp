// The drive as the results describe it (docs/results.md, "summary.json"):
// its elements and their kinds, and the nominal layout a report draws, as
// JSON text. The generated program and the interpreter's run carry it
// (rt::ProgramInfo::description) and write it into summary.json.
#pragma once

#include <string>

#include "compiler/ir.hpp"

namespace beltc {

// A JSON object, one element to a line so that a generated program's diff
// shows which element changed:
//   {"belt": {...}, "elements": [...], "pulleys": [...], "tensioners": [...],
//    "spans": [...], "couplings": [...]}
// Lengths in mm, angles in degrees (absolute, counter-clockwise from +x).
std::string driveDescription(const ir::Model& model);

}  // namespace beltc

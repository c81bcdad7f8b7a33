// Measured crank motion from a CSV file (physics.md §8): one engine cycle of
// the crank angle deviation, or of the crank speed, over time or over crank
// angle. Read and checked at compile time; the samples go into the IR (and so
// into the generated program, which does not read the file again).
#pragma once

#include <optional>
#include <string>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"
#include "compiler/schema.hpp"

namespace beltc {

// The block's properties: which columns hold the abscissa and the ordinate.
const ElementSchema& seriesSchema();

// `block` is `timeseries "file.csv" { time = "t [s]"  angle = "dphi [deg]" }`.
std::optional<ir::TimeSeries> readTimeSeries(const ast::Block& block, double cycleAngle,
                                             const std::string& baseDirectory,
                                             SourceManager& sources, Diagnostics& diagnostics);

}  // namespace beltc

// The checker: names, units and dimensions, value ranges and the route, from
// the AST to the IR (SI numbers, resolved references). Geometry comes after,
// in lowering (lower.hpp). All independent errors of a file are reported.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"

namespace beltc {

struct CheckOptions {
  // Directory against which relative file names in the drive (time-series
  // CSV files) are resolved: the drive file's directory.
  std::string baseDirectory = ".";
};

// Returns the model when there were no errors (warnings are fine).
std::optional<ir::Model> checkDrive(const ast::Drive& drive, SourceManager& sources,
                                    Diagnostics& diagnostics, const CheckOptions& options);

// Limits that keep a run finite: a drive file, however written, must not make
// beltc or the generated program run for hours or fill the disk.
inline constexpr long kMaxOperatingPoints = 10'000;
inline constexpr double kMaxCyclesPerOperatingPoint = 100'000;
// Names go into result file names (an analysis's "NAME-800rpm.csv", a rig's
// with its conditions), which a file system keeps under 255 bytes.
inline constexpr std::size_t kMaxNameLength = 100;
// Measured data belongs in a CSV time series; a drive file this large is not one.
inline constexpr std::size_t kMaxDriveFileBytes = 4 << 20;
inline constexpr double kMaxOutputSamples = 10'000'000;

}  // namespace beltc

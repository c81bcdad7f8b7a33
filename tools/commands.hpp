// The subcommands of `beltc`. Each returns the process exit status: 0 for
// success, 1 for errors in the drive file or the command line, 2 when
// operating points failed at run time.
#pragma once

#include <string>

#include "beltc/runtime/analysis.hpp"

namespace beltc {

int checkCommand(const std::string& file);
// The model IR, or with `equations` the equation IR.
int irCommand(const std::string& file, bool equations);
int emitCommand(const std::string& file, const std::string& output);
int buildCommand(const std::string& file, const std::string& executable);
int runCommand(const std::string& file, const rt::RunOptions& options);
int simCommand(const std::string& file, const rt::RunOptions& options);
// `beltc design FILE [--out DIR]`: the static design of each operating
// point on stdout, and as DIR/design.csv and DIR/design.json; 2 if one
// does not close.
int designCommand(const std::string& file, const std::string& outputDirectory);
// `beltc modes FILE [--out DIR]`: the linear modes of each operating point
// on stdout, and as DIR/modes.csv, DIR/campbell.csv and DIR/modes.json; 2
// if one has no static equilibrium to linearise about.
int modesCommand(const std::string& file, const std::string& outputDirectory);
// `beltc cache`: where the program cache is, its size and entries.
int cacheCommand();
// `beltc report DIR [DRIVE]`: DIR/report.html from the results in DIR (of
// DRIVE as it is now, when given); at most `seriesBudget` bytes of samples
// (0: the default).
int reportCommand(const std::string& directory, const std::string& driveFile,
                  std::size_t seriesBudget);
// `beltc cache clean [--older-than DAYS]`: removes the entries unused for
// that long (all by default).
int cacheCleanCommand(double olderThanDays);

// At most this many diagnostics are printed (0: all).
void setDiagnosticLimit(int limit);

// "beltc 0.1.0"
std::string versionText();

// results/<drive file name without extension>
std::string defaultOutputDirectory(const std::string& file);

}  // namespace beltc

// Compiling a generated drive program: the C++ compiler is called directly
// (no shell), with the runtime's include directories and libraries.
#pragma once

#include <string>
#include <vector>

namespace beltc {

// The compiler command line for `source` -> `executable`.
std::vector<std::string> compileCommand(const std::string& source, const std::string& executable);

enum class CompileOutcome {
  Compiled,
  CompilerMissing,  // the compiler cannot be started: the user's set-up, not beltc
  Failed,           // the compiler rejected the generated code: a bug in beltc
  Interrupted,      // beltc was told to stop while the compiler ran
};
struct CompileResult {
  CompileOutcome outcome;
  std::string message;  // why it could not start, or the compiler's output
};
CompileResult compileProgram(const std::string& source, const std::string& executable);

// A fingerprint of the runtime a program compiles against (headers, library,
// compiler and flags), part of the program cache's key.
std::string runtimeFingerprint();

}  // namespace beltc

#include "tools/build_program.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "beltc/config.hpp"
#include "compiler/hash.hpp"
#include "tools/process.hpp"

namespace beltc {
namespace fs = std::filesystem;

namespace {
std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> parts;
  std::stringstream in(list);
  std::string part;
  while (std::getline(in, part, ';'))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

std::string compiler() {
  const char* fromEnvironment = std::getenv("BELTC_CXX");
  return fromEnvironment && *fromEnvironment ? fromEnvironment : config::kCompiler;
}
}  // namespace

std::vector<std::string> compileCommand(const std::string& source, const std::string& executable) {
  // The precompiled header's directory comes first; the flags are the ones it
  // was built with (tools/CMakeLists.txt).
  std::vector<std::string> command = {compiler(), "-I" + std::string(config::kPrecompiledInclude)};
  for (const std::string& flag : split(config::kCompileFlags)) command.push_back(flag);
  // For developers and tests (e.g. -Werror): extra flags, separated by spaces.
  if (const char* extra = std::getenv("BELTC_EXTRA_CXXFLAGS"); extra && *extra) {
    std::stringstream words(extra);
    for (std::string flag; words >> flag;) command.push_back(flag);
  }
  command.push_back(source);
  command.push_back("-o");
  command.push_back(executable);
  command.push_back(config::kRuntimeLibrary);
  for (const std::string& lib : split(config::kLinkLibraries)) command.push_back(lib);
  return command;
}

CompileResult compileProgram(const std::string& source, const std::string& executable) {
  const ProcessResult r = runProcess(compileCommand(source, executable), true);
  if (!r.started)
    return {CompileOutcome::CompilerMissing, "cannot start the C++ compiler `" + compiler() +
                                                 "`: " + r.startError +
                                                 " (set BELTC_CXX to choose one)"};
  if (interruptedBy()) return {CompileOutcome::Interrupted, "interrupted"};
  if (r.exitCode != 0) return {CompileOutcome::Failed, r.output};
  return {CompileOutcome::Compiled, {}};
}

std::string runtimeFingerprint() {
  std::string data;
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::recursive_directory_iterator it(config::kRuntimeInclude, error), end;
       it != end && !error; it.increment(error))
    if (it->is_regular_file()) files.push_back(it->path());
  std::sort(files.begin(), files.end());
  files.push_back(config::kRuntimeLibrary);
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    data += f.string() + '\0' + hashHex(text.str());
  }
  for (const std::string& part : compileCommand("", "")) data += part + '\0';
  return hashHex(data);
}

}  // namespace beltc

#include "tools/commands.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "codegen/emit.hpp"
#include "compiler/frontend.hpp"
#include "compiler/hash.hpp"
#include "interpreter/simulate.hpp"
#include "tools/build_program.hpp"

namespace beltc {
namespace fs = std::filesystem;

namespace {

std::optional<ir::Model> frontEnd(const std::string& file) {
  SourceManager sources;
  Diagnostics diagnostics(sources);
  std::optional<ir::Model> model = compileDrive(file, sources, diagnostics);
  diagnostics.print(std::cerr);
  return model;
}

bool writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

std::string firstLines(const std::string& text, int count) {
  std::size_t end = 0;
  for (int i = 0; i < count && end != std::string::npos; ++i) {
    end = text.find('\n', end);
    if (end != std::string::npos) ++end;
  }
  return end == std::string::npos ? text : text.substr(0, end) + "...\n";
}

// Compiles the emitted program; reports a failure as the bug it is.
bool compileEmitted(const std::string& source, const std::string& executable) {
  std::string message;
  if (compileProgram(source, executable, message)) return true;
  std::cerr << "error: compiling the generated program failed; this is a bug in beltc, please "
               "report it with the drive file.\n"
            << firstLines(message, 40);
  return false;
}

std::vector<std::string> programArguments(const std::string& executable, const rt::RunOptions& o) {
  std::vector<std::string> args = {executable, "--out", o.outputDirectory};
  if (!o.onlyAnalysis.empty()) args.insert(args.end(), {"--analysis", o.onlyAnalysis});
  if (!o.writeSeries) args.push_back("--no-series");
  if (o.quiet) args.push_back("--quiet");
  if (o.jobs > 0) args.insert(args.end(), {"--jobs", std::to_string(o.jobs)});
  return args;
}

}  // namespace

std::string defaultOutputDirectory(const std::string& file) {
  return (fs::path("results") / fs::path(file).stem()).string();
}

int checkCommand(const std::string& file) {
  return frontEnd(file) ? 0 : 1;
}

int irCommand(const std::string& file) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  std::cout << ir::print(*model);
  return 0;
}

int emitCommand(const std::string& file, const std::string& output) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  const std::string code = emitCpp(*model);
  if (output.empty() || output == "-") {
    std::cout << code;
    return 0;
  }
  if (!writeFile(output, code)) {
    std::cerr << "error: cannot write " << output << "\n";
    return 1;
  }
  return 0;
}

int buildCommand(const std::string& file, const std::string& executable) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  const std::string code = emitCpp(*model);
  std::error_code error;
  const fs::path directory = fs::path(cacheDirectory()) / ("build-" + hashHex(code));
  fs::create_directories(directory, error);
  const std::string source = (directory / (fs::path(file).stem().string() + ".cpp")).string();
  const std::string built = (directory / "drive").string();
  if (!writeFile(source, code)) {
    std::cerr << "error: cannot write " << source << "\n";
    return 1;
  }
  if (!compileEmitted(source, built)) return 1;
  // Compiled in the cache, then copied: a place the user cannot write to is
  // their error, not a compiler failure.
  fs::copy_file(built, executable, fs::copy_options::overwrite_existing, error);
  if (error) {
    std::cerr << "error: cannot write " << executable << ": " << error.message() << "\n";
    return 1;
  }
  return 0;
}

int runCommand(const std::string& file, const rt::RunOptions& options) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  const std::string code = emitCpp(*model);
  const std::string key = hashHex(code + '\0' + runtimeFingerprint());
  const fs::path directory = fs::path(cacheDirectory()) / key;
  const fs::path executable = directory / "drive";
  std::error_code error;
  if (!fs::exists(executable, error)) {
    fs::create_directories(directory, error);
    const std::string source = (directory / "drive.cpp").string();
    const std::string partial =
        (directory / ("drive.partial." + std::to_string(getpid()))).string();
    if (!writeFile(source, code)) {
      std::cerr << "error: cannot write " << source << "\n";
      return 1;
    }
    if (!options.quiet)
      std::cout << "compiling " << file << " (cached in " << directory.string() << ")\n";
    if (!compileEmitted(source, partial)) return 1;
    fs::rename(partial, executable, error);
    if (error) {
      std::cerr << "error: cannot place the program in the cache: " << error.message() << "\n";
      return 1;
    }
  }
  std::cout.flush();
  const ProcessResult r = runProcess(programArguments(executable.string(), options), false);
  if (!r.started) {
    std::cerr << "error: cannot start " << executable.string() << "\n";
    return 1;
  }
  return r.exitCode;
}

int simCommand(const std::string& file, const rt::RunOptions& options) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  return interp::simulate(*model, options);
}

}  // namespace beltc

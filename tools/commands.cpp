#include "tools/commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "beltc/runtime/output.hpp"
#include "beltc/runtime/program.hpp"
#include "beltc/runtime/suggest.hpp"
#include "codegen/emit.hpp"
#include "compiler/equation_builder.hpp"
#include "compiler/frontend.hpp"
#include "compiler/hash.hpp"
#include "compiler/results.hpp"
#include "compiler/version.hpp"
#include "design/design.hpp"
#include "design/modes.hpp"
#include "interpreter/simulate.hpp"
#include "tools/files.hpp"
#include "tools/process.hpp"
#include "tools/program_cache.hpp"

namespace beltc {
namespace fs = std::filesystem;

namespace {

int diagnosticLimit = Diagnostics::kDefaultLimit;

std::optional<ir::Model> frontEnd(const std::string& file) {
  SourceManager sources;
  Diagnostics diagnostics(sources);
  std::optional<ir::Model> model = compileDrive(file, sources, diagnostics);
  diagnostics.print(std::cerr, diagnosticLimit);
  return model;
}

// `--analysis NAME` names one of the drive's analyses or rigs: said before
// anything is compiled or run, with the names there are.
bool analysisNamed(const ir::Model& model, const std::string& file, const std::string& name) {
  if (name.empty()) return true;
  std::vector<std::string> names;
  for (const ir::Analysis& a : model.analyses) names.push_back(a.name);
  for (const ir::Rig& r : model.rigs) names.push_back(r.name);
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  std::cerr << "error: " << file << " has no analysis or rig named `" << name << "`"
            << rt::meantOrListed(name, names, "it has") << "\n";
  return false;
}

std::vector<std::string> programArguments(const std::string& executable, const rt::RunOptions& o) {
  std::vector<std::string> args = {executable, "--out", o.outputDirectory};
  if (!o.onlyAnalysis.empty()) args.insert(args.end(), {"--analysis", o.onlyAnalysis});
  if (!o.writeSeries) args.push_back("--no-series");
  if (o.quiet) args.push_back("--quiet");
  if (o.jobs > 0) args.insert(args.end(), {"--jobs", std::to_string(o.jobs)});
  if (o.resume) args.push_back("--resume");
  return args;
}

}  // namespace

void setDiagnosticLimit(int limit) {
  diagnosticLimit = limit;
}

std::string versionText() {
  return std::string("beltc ") + kBeltcVersion;
}

std::string defaultOutputDirectory(const std::string& file) {
  return (fs::path("results") / rt::resultsName(fs::path(file).stem().string())).string();
}

int checkCommand(const std::string& file) {
  return frontEnd(file) ? 0 : 1;
}

int irCommand(const std::string& file, bool equations) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  if (!equations)
    std::cout << ir::print(*model);
  else if (model->rigOnly)
    std::cout << model->name << " holds test rigs only: it has no equations of motion\n";
  else
    std::cout << eq::print(eq::buildEquations(*model));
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
  std::string error;
  if (!writeFileAtomically(output, code, error)) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  return 0;
}

namespace {
// The program of the drive, from the cache (compiled if it is not there).
std::optional<fs::path> cachedProgram(const ir::Model& model, const std::string& file, bool quiet,
                                      int& status) {
  std::string error;
  std::optional<ProgramCache> cache = ProgramCache::open(error);
  if (!cache) {
    std::cerr << "error: " << error << "\n";
    status = 1;
    return std::nullopt;
  }
  return cache->program(emitCpp(model), file, quiet, status);
}
}  // namespace

int buildCommand(const std::string& file, const std::string& executable) {
  const auto model = frontEnd(file);
  if (!model) return 1;
  int status = 1;
  const std::optional<fs::path> program = cachedProgram(*model, file, true, status);
  if (!program) return status;
  // Copied from the cache and renamed into place: a build that fails or is
  // killed leaves no half-written program, and concurrent builds to one
  // path each publish a whole one.
  std::string contents, error;
  rt::AtomicFile out;
  out.makeExecutable();
  if (!readWholeFile(*program, contents, error) || !out.open(executable) ||
      !out.write(contents) || !out.commit()) {
    std::cerr << "error: " << (error.empty() ? out.error() : error) << "\n";
    return 1;
  }
  return 0;
}

namespace {

// A drive that is laid out at its analyses' speeds (not a file of rigs, not
// one without analyses): `purpose` ("to lay out") and `what` ("the design
// is laid out") say what for, in the messages.
std::optional<ir::Model> driveWithAnalyses(const std::string& file, const std::string& purpose,
                                           const std::string& what) {
  auto model = frontEnd(file);
  if (!model) return std::nullopt;
  if (model->rigOnly) {
    std::cerr << "error: " << file << " holds test rigs only: it has no drive " << purpose << "\n";
    return std::nullopt;
  }
  if (model->analyses.empty()) {
    std::cerr << "error: " << file << " has no analysis: " << what
              << " at the speeds of its analyses (add one, e.g. `analysis Idle { speed = 800 "
                 "rpm }`)\n";
    return std::nullopt;
  }
  return model;
}

// Files into the directory (made if need be), each written whole or not at all.
bool writeFiles(const std::string& directory,
                const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  std::string error;
  for (const auto& [name, text] : files)
    if (!writeFileAtomically((fs::path(directory) / name).string(), text, error)) {
      std::cerr << "error: " << error << "\n";
      return false;
    }
  return true;
}

// The linear modes of the analyses with `modes = true` (of --analysis
// alone, if given) beside the results of a run that wrote them (status 0
// or 2): modes.csv, campbell.csv and modes.json, as `beltc modes` has them.
int writeRunModes(const ir::Model& m, const rt::RunOptions& options, int status) {
  if (status != 0 && status != 2) return status;
  const auto selected = [&](const ir::Analysis& a) {
    return a.modes && (options.onlyAnalysis.empty() || a.name == options.onlyAnalysis);
  };
  if (std::none_of(m.analyses.begin(), m.analyses.end(), selected)) return status;
  const design::DriveModes d = design::modesOf(m, selected);
  if (!writeFiles(options.outputDirectory,
                  design::modesFiles(d, kBeltcVersion)))
    return 1;
  if (!options.quiet)
    std::cout << "linear modes in " << options.outputDirectory
              << "/ (modes.csv, campbell.csv, modes.json)\n";
  return status;
}

// The static design (design.json, as `beltc design --out` writes it) beside
// the results of a run that wrote them (status 0 or 2), for the report.
int writeRunDesign(const ir::Model& m, const rt::RunOptions& options, int status) {
  if (status != 0 && status != 2) return status;
  if (!writeFiles(options.outputDirectory,
                  {{"design.json", design::json(design::designOf(m), kBeltcVersion)}}))
    return 1;
  return status;
}

// What beltc run and sim write after the analyses: the modes, the design,
// and with --report the report.
int afterRun(const ir::Model& m, const std::string& file, const rt::RunOptions& options,
             int status) {
  if (!rt::runsAnalyses(runtimeAnalyses(m), options)) return status;
  status = writeRunDesign(m, options, writeRunModes(m, options, status));
  if (!options.report) return status;
  return rt::reportAfterRun(options, kBeltcVersion, m.identity, file, status);
}

}  // namespace

int reportCommand(const std::string& directory, const std::string& driveFile,
                  std::size_t seriesBudget) {
  rt::ReportRequest request;
  request.directory = directory;
  request.version = kBeltcVersion;
  if (seriesBudget) request.seriesBudget = seriesBudget;
  if (!driveFile.empty()) {
    const auto model = frontEnd(driveFile);
    if (!model) return 1;
    request.identity = model->identity;
    request.driveFile = driveFile;
  }
  const auto start = std::chrono::steady_clock::now();
  const rt::ReportOutcome outcome = rt::writeReport(request);
  if (!rt::sayReport(outcome, directory, true)) return 1;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char line[96];
  std::snprintf(line, sizeof line, " (%.2f MB, written in %.2f s)\n",
                static_cast<double>(outcome.bytes) / 1e6, seconds);
  std::cout << "report in " << directory << "/" << rt::kReportFile << line;
  return 0;
}

int runCommand(const std::string& file, const rt::RunOptions& options) {
  const auto model = frontEnd(file);
  if (!model || !analysisNamed(*model, file, options.onlyAnalysis)) return 1;
  int status = 1;
  const std::optional<fs::path> program = cachedProgram(*model, file, options.quiet, status);
  if (!program) return status;
  std::cout.flush();
  const ProcessResult r = runProcess(programArguments(program->string(), options), false);
  if (!r.started) {
    if (interruptedBy()) return 128 + interruptedBy();
    std::cerr << "error: cannot start " << program->string() << ": " << r.startError << "\n";
    return 1;
  }
  return afterRun(*model, file, options, r.exitCode);
}

namespace {
std::string megabytes(std::uintmax_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return text;
}

std::string utcTime(fs::file_time_type time) {
  const std::time_t t =
      std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(time));
  std::tm parts{};
  gmtime_r(&t, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &parts);
  return text;
}
}  // namespace

int cacheCommand() {
  std::string error;
  std::optional<ProgramCache> cache = ProgramCache::open(error);
  if (!cache) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  const std::vector<ProgramCache::Entry> entries = cache->entries();
  std::uintmax_t total = 0;
  for (const ProgramCache::Entry& e : entries) total += e.bytes;
  std::cout << "program cache " << cache->directory().string() << ": " << entries.size()
            << (entries.size() == 1 ? " program, " : " programs, ") << megabytes(total) << "\n";
  for (const ProgramCache::Entry& e : entries)
    std::cout << "  " << e.key << "  " << megabytes(e.bytes) << "  last used "
              << utcTime(e.lastUsed) << "  " << (e.driveFile.empty() ? "?" : e.driveFile)
              << (e.intact ? "" : "  (damaged: rebuilt at its next use)") << "\n";
  return 0;
}

int cacheCleanCommand(double olderThanDays) {
  std::string error;
  std::optional<ProgramCache> cache = ProgramCache::open(error);
  if (!cache) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  const auto [count, bytes] = cache->clean(std::chrono::seconds(
      static_cast<long long>(std::min(olderThanDays, 1e6) * 86400.0)));
  std::cout << "removed " << count << (count == 1 ? " program" : " programs") << " ("
            << megabytes(bytes) << ") from " << cache->directory().string() << "\n";
  return 0;
}

int designCommand(const std::string& file, const std::string& outputDirectory) {
  const auto model = driveWithAnalyses(file, "to lay out", "the design is laid out");
  if (!model) return 1;
  const design::DriveDesign d = design::designOf(*model);
  std::cout << design::table(d);
  if (!outputDirectory.empty() &&
      !writeFiles(outputDirectory, {{"design.csv", design::csv(d)},
                                    {"design.json", design::json(d, kBeltcVersion)}}))
    return 1;
  return d.closes() ? 0 : 2;
}

int modesCommand(const std::string& file, const std::string& outputDirectory) {
  const auto model = driveWithAnalyses(file, "to linearise", "the modes are found");
  if (!model) return 1;
  const design::DriveModes d = design::modesOf(*model);
  std::cout << design::modesTable(d);
  if (!outputDirectory.empty() &&
      !writeFiles(outputDirectory,
                  design::modesFiles(d, kBeltcVersion)))
    return 1;
  const bool all = std::all_of(d.points.begin(), d.points.end(),
                               [](const design::OperatingPointModes& p) { return p.solved; });
  return all ? 0 : 2;
}

int simCommand(const std::string& file, const rt::RunOptions& options) {
  const auto model = frontEnd(file);
  if (!model || !analysisNamed(*model, file, options.onlyAnalysis)) return 1;
  return afterRun(*model, file, options, interp::simulate(*model, options));
}

}  // namespace beltc

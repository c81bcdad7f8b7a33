// beltc: check, inspect, emit, build, run and simulate belt drives.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>
#include <string_view>

#include "beltc/runtime/program.hpp"

#include "tools/commands.hpp"

namespace {
// --jobs N: a whole number >= 1, said so plainly when it is not.
const CLI::Validator positiveWholeNumber(
    [](std::string& text) {
      int jobs = 0;
      return beltc::rt::parseJobs(text, jobs) ? std::string()
                                              : "needs a positive whole number, not `" + text + "`";
    },
    "N");
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"beltc: belt-drive models compiled to C++ simulation programs"};
  app.require_subcommand(1);
  std::string file, output;
  beltc::rt::RunOptions options;

  auto* check = app.add_subcommand("check", "check a drive file; exit status 1 if it has errors");
  auto* ir = app.add_subcommand("ir", "print the model IR of a drive file");
  auto* emit = app.add_subcommand("emit", "write the generated C++ (to stdout without -o)");
  auto* build = app.add_subcommand("build", "emit the C++ and compile it to an executable");
  auto* run = app.add_subcommand("run", "build (cached by content hash) and run the analyses");
  auto* sim = app.add_subcommand("sim", "run the analyses with the interpreter (no C++ compile)");
  auto* cache = app.add_subcommand("cache", "show the program cache: where it is, its programs");
  auto* clean = cache->add_subcommand("clean", "remove the cached programs");
  double olderThanDays = 0;
  clean->add_option("--older-than", olderThanDays, "only those unused for DAYS days")
      ->check(CLI::NonNegativeNumber);
  app.set_version_flag("--version", beltc::versionText());
  for (CLI::App* command : {check, ir, emit, build, run, sim})
    command->add_option("file", file, "drive file (*.belt)")->required();
  emit->add_option("-o,--output", output, "C++ file to write");
  build->add_option("-o,--output", output, "executable to write")->required();
  for (CLI::App* command : {run, sim}) {
    command->add_option("--out", options.outputDirectory,
                        "output directory (default: results/<drive file name>)");
    command->add_option("--analysis", options.onlyAnalysis, "run only this analysis");
    command->add_flag(
        "--no-series", [&](std::int64_t) { options.writeSeries = false; },
        "write summary.csv only, no time series");
    command->add_flag("--quiet", options.quiet, "no progress lines");
    command->add_flag("--resume", options.resume,
                      "keep the complete results of an interrupted run and run only the rest");
    command
        ->add_option("-j,--jobs", options.jobs,
                     "operating points simulated at once (default: one per processor)")
        ->check(positiveWholeNumber);
  }
  options.outputDirectory.clear();
  // Errors on the command line exit with status 1, as the README says (CLI11's
  // own codes would be 105-109); --help with 0.
  const auto& commands = app.get_subcommands([](CLI::App*) { return true; });
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(commands.begin(), commands.end(),
                   [&](const CLI::App* c) { return c->get_name() == std::string_view(argv[1]); })) {
    std::string names;
    for (std::size_t i = 0; i < commands.size(); ++i)
      names += (i == 0 ? "" : i + 1 == commands.size() ? " and " : ", ") + commands[i]->get_name();
    std::cerr << "error: unknown command `" << argv[1] << "`; the commands are " << names
              << " (beltc --help)\n";
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (options.outputDirectory.empty())
    options.outputDirectory = beltc::defaultOutputDirectory(file);

  // Every failure is a message and exit status 1, even running out of memory
  // on a huge drive file.
  try {
    if (*check) return beltc::checkCommand(file);
    if (*ir) return beltc::irCommand(file);
    if (*emit) return beltc::emitCommand(file, output);
    if (*build) return beltc::buildCommand(file, output);
    if (*run) return beltc::runCommand(file, options);
    if (*sim) return beltc::simCommand(file, options);
    if (*clean) return beltc::cacheCleanCommand(olderThanDays);
    if (*cache) return beltc::cacheCommand();
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory working on " << file << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << " (this is a bug in beltc, please report it)\n";
    return 1;
  }
  return 0;
}

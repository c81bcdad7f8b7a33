// beltc: check, inspect, emit, build, run and simulate belt drives.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>
#include <string_view>

#include "beltc/runtime/program.hpp"
#include "beltc/runtime/suggest.hpp"
#include "compiler/diagnostics.hpp"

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

// What is wrong with the command line, said plainly: an unknown option with
// the one meant ("--ot": did you mean `--out`?), else CLI11's own words.
std::string parseErrorMessage(CLI::App& app, int argc, char** argv, const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) return what;
  // The options of the subcommand given (or of beltc itself).
  CLI::App* command = &app;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (argc > 1 && sub->get_name() == argv[1]) command = sub;
  std::vector<std::string> known;
  for (const CLI::Option* option : command->get_options()) {
    for (const std::string& name : option->get_lnames()) known.push_back("--" + name);
    for (const std::string& name : option->get_snames()) known.push_back("-" + name);
  }
  std::vector<std::string> unknown, stray;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (what.find(arg) == std::string::npos) continue;
    (arg.starts_with("-") ? unknown : stray).push_back(arg.substr(0, arg.find('=')));
  }
  if (!unknown.empty())
    return "unknown option `" + unknown.front() + "`" +
           beltc::rt::didYouMean(unknown.front(), known);
  if (!stray.empty()) return "unexpected argument `" + stray.front() + "`";
  return what;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"beltc: belt-drive models compiled to C++ simulation programs"};
  app.require_subcommand(1);
  std::string file, output;
  beltc::rt::RunOptions options;

  auto* check = app.add_subcommand("check", "check a drive file; exit status 1 if it has errors");
  auto* ir = app.add_subcommand("ir", "print the model IR of a drive file");
  bool equations = false;
  ir->add_flag("--equations", equations,
               "print the equation IR instead: the model's functions as the back ends take them");
  auto* emit = app.add_subcommand("emit", "write the generated C++ (to stdout without -o)");
  auto* build = app.add_subcommand("build", "emit the C++ and compile it to an executable");
  auto* run = app.add_subcommand("run", "build (cached by content hash) and run the analyses");
  auto* sim = app.add_subcommand("sim", "run the analyses with the interpreter (no C++ compile)");
  auto* design = app.add_subcommand("design",
                                    "the static design of each operating point: lengths, spans, "
                                    "wraps, hub loads, slip margins, arms; exit status 2 if one "
                                    "does not close");
  std::string designOut;
  design->add_option("--out", designOut, "also write DIR/design.csv and DIR/design.json");
  auto* modes = app.add_subcommand("modes",
                                   "the linear modes of each operating point (arms free and "
                                   "stuck), the Campbell diagram and the resonance speeds");
  std::string modesOut;
  modes->add_option("--out", modesOut,
                    "also write DIR/modes.csv, DIR/campbell.csv and DIR/modes.json");
  auto* report = app.add_subcommand(
      "report", "write DIR/report.html: the results in DIR as one self-contained web page");
  std::string reportDirectory, reportDrive;
  std::size_t reportBudget = 0;
  report->add_option("dir", reportDirectory, "results directory (of beltc run or sim)")
      ->required();
  report->add_option("drive", reportDrive,
                     "the drive file: refuse results that are not of it as it is now");
  report->add_option("--series-bytes", reportBudget,
                     "bytes of time-series samples the report may hold (default 3000000); "
                     "longer series are decimated, their least and greatest values kept");
  auto* cache = app.add_subcommand("cache", "show the program cache: where it is, its programs");
  auto* clean = cache->add_subcommand("clean", "remove the cached programs");
  double olderThanDays = 0;
  clean->add_option("--older-than", olderThanDays, "only those unused for DAYS days")
      ->check(CLI::NonNegativeNumber);
  app.set_version_flag("--version", beltc::versionText());
  int maxErrors = beltc::Diagnostics::kDefaultLimit;
  for (CLI::App* command : {check, ir, emit, build, run, sim, design, modes}) {
    command->add_option("file", file, "drive file (*.belt)")->required();
    command
        ->add_option("--max-errors", maxErrors,
                     "print at most N diagnostics (default " +
                         std::to_string(beltc::Diagnostics::kDefaultLimit) + "; 0: all)")
        ->check(CLI::NonNegativeNumber);
  }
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
    command->add_flag("--report", options.report,
                      "then write DIR/report.html, the results as one web page");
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
    std::vector<std::string> names;
    for (const CLI::App* c : commands) names.push_back(c->get_name());
    std::cerr << "error: unknown command `" << argv[1] << "`"
              << beltc::rt::meantOrListed(argv[1], names, "the commands are") << " (beltc --help)\n";
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << parseErrorMessage(app, argc, argv, e) << " (beltc "
              << (argc > 1 && argv[1][0] != '-' ? std::string(argv[1]) + " " : "") << "--help)\n";
    return 1;
  }
  beltc::setDiagnosticLimit(maxErrors);
  if (options.outputDirectory.empty())
    options.outputDirectory = beltc::defaultOutputDirectory(file);

  // Every failure is a message and exit status 1, even running out of memory
  // on a huge drive file.
  try {
    if (*check) return beltc::checkCommand(file);
    if (*ir) return beltc::irCommand(file, equations);
    if (*emit) return beltc::emitCommand(file, output);
    if (*build) return beltc::buildCommand(file, output);
    if (*run) return beltc::runCommand(file, options);
    if (*sim) return beltc::simCommand(file, options);
    if (*design) return beltc::designCommand(file, designOut);
    if (*modes) return beltc::modesCommand(file, modesOut);
    if (*report) return beltc::reportCommand(reportDirectory, reportDrive, reportBudget);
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

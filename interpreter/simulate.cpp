#include "interpreter/simulate.hpp"

#include <filesystem>

#include "beltc/runtime/program.hpp"
#include "compiler/description.hpp"
#include "compiler/results.hpp"
#include "compiler/version.hpp"
#include "interpreter/interpreted_model.hpp"

namespace beltc::interp {

int simulate(const ir::Model& model, const rt::RunOptions& options) {
  const std::vector<rt::AnalysisSpec> analyses = runtimeAnalyses(model);
  const std::string description = driveDescription(model);
  const std::string source = std::filesystem::path(model.sourceFile).filename().string();
  const rt::ProgramInfo info = {model.name, model.resultsName, model.identity, kBeltcVersion,
                                source,     model.sourceHash,  description};
  rt::installStopHandlers();
  return rt::runProgram(info, analyses, runtimeRigs(model), options,
                        [&](rt::ResultsDirectory& directory) {
                          InterpretedModel interpreted(model);
                          return rt::runAnalyses(interpreted, analyses, options, directory);
                        });
}

}  // namespace beltc::interp

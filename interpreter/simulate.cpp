#include "interpreter/simulate.hpp"

#include "beltc/runtime/program.hpp"
#include "compiler/results.hpp"
#include "compiler/version.hpp"
#include "interpreter/interpreted_model.hpp"

namespace beltc::interp {

int simulate(const ir::Model& model, const rt::RunOptions& options) {
  const std::vector<rt::AnalysisSpec> analyses = runtimeAnalyses(model);
  const rt::ProgramInfo info = {model.name, model.resultsName, model.identity, kBeltcVersion};
  rt::installStopHandlers();
  return rt::runProgram(info, analyses, runtimeRigs(model), options,
                        [&](rt::ResultsDirectory& directory) {
                          InterpretedModel interpreted(model);
                          return rt::runAnalyses(interpreted, analyses, options, directory);
                        });
}

}  // namespace beltc::interp

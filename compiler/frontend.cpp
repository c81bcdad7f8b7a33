#include "compiler/frontend.hpp"

#include <filesystem>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/output.hpp"
#include "compiler/check.hpp"
#include "compiler/hash.hpp"
#include "compiler/lower.hpp"
#include "compiler/syntax.hpp"
#include "compiler/version.hpp"

namespace beltc {

namespace {
std::string tooLarge(std::uintmax_t bytes) {
  return "has " + rt::formatShort(static_cast<double>(bytes) / 1048576.0) +
         " MB; a drive file has at most " + std::to_string(kMaxDriveFileBytes >> 20) +
         " MB (measured data belongs in a CSV time series)";
}

std::optional<ir::Model> compileSource(int file, SourceManager& sources, Diagnostics& diagnostics,
                                       const std::string& baseDirectory) {
  const SourceFile& source = sources.file(file);
  if (source.text.size() > kMaxDriveFileBytes) {
    diagnostics.report(Code::LimitExceeded, {file, 1, 1, 1},
                       "the drive file " + tooLarge(source.text.size()));
    return std::nullopt;
  }
  if (const Location bad = source.firstInvalidUtf8(file); bad.valid()) {
    diagnostics.report(Code::StrayCharacter, bad, "the file is not valid UTF-8 text");
    return std::nullopt;
  }
  std::optional<ast::Drive> drive = parseDrive(sources, file, diagnostics);
  if (!drive) return std::nullopt;
  CheckOptions options;
  options.baseDirectory = baseDirectory;
  std::optional<ir::Model> model = checkDrive(*drive, sources, diagnostics, options);
  if (!model) return std::nullopt;
  model->sourceFile = std::filesystem::path(source.path).filename().string();
  model->sourceHash = hashHex(source.text);
  model->resultsName = rt::resultsName(std::filesystem::path(source.path).stem().string());
  if (!lowerModel(*model, diagnostics)) return std::nullopt;
  // What the results depend on: beltc's version and the model, its time
  // series' hashes included, but not where the drive file says it (an edited
  // comment keeps the results of an interrupted run resumable).
  model->identity = hashHex(std::string(kBeltcVersion) + '\0' + ir::print(*model, false));
  return model;
}
}  // namespace

std::optional<ir::Model> compileDrive(const std::string& path, SourceManager& sources,
                                      Diagnostics& diagnostics) {
  const SourceManager::Loaded loaded = sources.load(path, kMaxDriveFileBytes);
  if (loaded.tooLarge) {
    diagnostics.report(Code::LimitExceeded, {}, "`" + path + "` " + tooLarge(loaded.size));
    return std::nullopt;
  }
  if (loaded.file < 0) {
    diagnostics.report(Code::UnreadableFile, {},
                       "cannot read drive file `" + path + "`: " + loaded.why);
    return std::nullopt;
  }
  const int file = loaded.file;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return compileSource(file, sources, diagnostics, parent.empty() ? "." : parent.string());
}

std::optional<ir::Model> compileDriveText(const std::string& name, const std::string& text,
                                          SourceManager& sources, Diagnostics& diagnostics,
                                          const std::string& baseDirectory) {
  return compileSource(sources.add(name, text), sources, diagnostics, baseDirectory);
}

}  // namespace beltc

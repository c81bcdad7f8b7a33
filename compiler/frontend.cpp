#include "compiler/frontend.hpp"

#include <filesystem>

#include "compiler/check.hpp"
#include "compiler/hash.hpp"
#include "compiler/lower.hpp"
#include "compiler/syntax.hpp"

namespace beltc {
namespace {

// The first byte that is not part of valid UTF-8, or npos.
std::size_t invalidUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    int extra = c < 0x80           ? 0
                : (c >> 5) == 0x6  ? 1
                : (c >> 4) == 0xE  ? 2
                : (c >> 3) == 0x1E ? 3
                                   : -1;
    if (extra < 0 || (c >= 0x80 && c < 0xC2) || c > 0xF4) return i;
    for (int k = 1; k <= extra; ++k) {
      if (i + static_cast<std::size_t>(k) >= text.size() ||
          (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xC0) != 0x80)
        return i;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return std::string::npos;
}

Location locationOfOffset(const SourceFile& file, int index, std::size_t offset) {
  int line = 1;
  while (line < file.lineCount() && file.lineStarts[static_cast<std::size_t>(line)] <= offset)
    ++line;
  const std::size_t start = file.lineStarts[static_cast<std::size_t>(line - 1)];
  int column = 1;
  for (std::size_t i = start; i < offset; ++i)
    column += (static_cast<unsigned char>(file.text[i]) & 0xC0) != 0x80;
  return {index, line, column, 1};
}

}  // namespace

namespace {
std::optional<ir::Model> compileSource(int file, SourceManager& sources, Diagnostics& diagnostics,
                                       const std::string& baseDirectory) {
  const SourceFile& source = sources.file(file);
  if (source.text.size() > kMaxDriveFileBytes) {
    diagnostics.report(Code::LimitExceeded, {file, 1, 1, 1},
                       "the drive file has " + std::to_string(source.text.size() >> 20) +
                           " MB; a drive file has at most " + std::to_string(kMaxDriveFileBytes >> 20) +
                           " MB (measured data belongs in a CSV time series)");
    return std::nullopt;
  }
  if (const std::size_t bad = invalidUtf8(source.text); bad != std::string::npos) {
    diagnostics.report(Code::StrayCharacter, locationOfOffset(source, file, bad),
                       "the file is not valid UTF-8 text");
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
  if (!lowerModel(*model, diagnostics)) return std::nullopt;
  return model;
}
}  // namespace

std::optional<ir::Model> compileDrive(const std::string& path, SourceManager& sources,
                                      Diagnostics& diagnostics) {
  const int file = sources.load(path);
  if (file < 0) {
    diagnostics.report(Code::UnreadableFile, {}, "cannot read drive file `" + path + "`");
    return std::nullopt;
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return compileSource(file, sources, diagnostics, parent.empty() ? "." : parent.string());
}

std::optional<ir::Model> compileDriveText(const std::string& name, const std::string& text,
                                          SourceManager& sources, Diagnostics& diagnostics,
                                          const std::string& baseDirectory) {
  return compileSource(sources.add(name, text), sources, diagnostics, baseDirectory);
}

}  // namespace beltc

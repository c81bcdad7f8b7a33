#include "compiler/source.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>

namespace beltc {

SourceFile::SourceFile(std::string path_, std::string text_)
    : path(std::move(path_)), text(std::move(text_)) {
  lineStarts.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lineStarts.push_back(i + 1);
}

std::string_view SourceFile::lineText(int line) const {
  if (line < 1 || line > lineCount()) return {};
  const std::size_t begin = lineStarts[static_cast<std::size_t>(line - 1)];
  std::size_t end = line < lineCount() ? lineStarts[static_cast<std::size_t>(line)] : text.size();
  while (end > begin && (text[end - 1] == '\n' || text[end - 1] == '\r')) --end;
  return std::string_view(text).substr(begin, end - begin);
}

namespace {
// The first byte that is not part of valid UTF-8, or npos: well-formed
// sequences only (Unicode's table 3-7), so no overlong form (E0 8F 8A, which
// the fuzzer found ANTLR's decoder to throw on), no surrogate and nothing
// above U+10FFFF.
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
    // The second byte's range, narrower after E0, ED, F0 and F4.
    const unsigned char low = c == 0xE0 ? 0xA0 : c == 0xF0 ? 0x90 : 0x80;
    const unsigned char high = c == 0xED ? 0x9F : c == 0xF4 ? 0x8F : 0xBF;
    for (int k = 1; k <= extra; ++k) {
      if (i + static_cast<std::size_t>(k) >= text.size()) return i;
      const unsigned char next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if (k == 1 ? (next < low || next > high) : (next & 0xC0) != 0x80) return i;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return std::string::npos;
}
}  // namespace

Location SourceFile::firstInvalidUtf8(int index) const {
  const std::size_t offset = invalidUtf8(text);
  if (offset == std::string::npos) return {};
  int line = 1;
  while (line < lineCount() && lineStarts[static_cast<std::size_t>(line)] <= offset) ++line;
  int column = 1;
  for (std::size_t i = lineStarts[static_cast<std::size_t>(line - 1)]; i < offset; ++i)
    column += (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80;
  return {index, line, column, 1};
}

int SourceManager::add(std::string path, std::string text) {
  files_.push_back(std::make_unique<SourceFile>(std::move(path), std::move(text)));
  return static_cast<int>(files_.size()) - 1;
}

SourceManager::Loaded SourceManager::load(const std::string& path, std::uintmax_t maxBytes) {
  Loaded result;
  const auto fail = [&](int why) {
    result.why = std::generic_category().message(why);
    return result;
  };
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return fail(errno);
  struct stat info {};
  if (fstat(fileno(file.get()), &info) != 0) return fail(errno);
  if (S_ISDIR(info.st_mode)) return fail(EISDIR);
  if (!S_ISREG(info.st_mode)) {
    result.why = "not a regular file";  // a device or a pipe: it may never end
    return result;
  }
  result.size = static_cast<std::uintmax_t>(info.st_size);
  if (result.size > maxBytes) {
    result.tooLarge = true;
    result.why = "too large";
    return result;
  }
  std::string text(result.size, '\0');
  const std::size_t got = std::fread(text.data(), 1, text.size(), file.get());
  if (std::ferror(file.get())) return fail(errno ? errno : EIO);
  text.resize(got);  // it may have shrunk since
  result.file = add(path, std::move(text));
  return result;
}

}  // namespace beltc

// Source files and locations. Every AST node and IR element carries a
// Location so that a diagnostic (compile time or run time) can point at the
// drive file's line and column.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace beltc {

// A position in a source file: 1-based line and column (columns count Unicode
// code points, as ANTLR does), and the length of the range in code points.
struct Location {
  int file = -1;  // index in the SourceManager; -1: no location
  int line = 0;
  int column = 0;
  int length = 1;

  bool valid() const { return file >= 0 && line > 0; }
};

struct SourceFile {
  std::string path;  // as the user gave it (never made absolute in output)
  std::string text;
  std::vector<std::size_t> lineStarts;  // byte offset of each line

  SourceFile(std::string path, std::string text);
  // The text of a 1-based line, without its line break.
  std::string_view lineText(int line) const;
  // Where the text stops being valid UTF-8 (file `index`); invalid if it never does.
  Location firstInvalidUtf8(int index) const;
  int lineCount() const { return static_cast<int>(lineStarts.size()); }
};

class SourceManager {
 public:
  // Returns the file index.
  int add(std::string path, std::string text);
  struct Loaded {
    int file = -1;           // the file index, or -1
    std::string why;         // why it cannot be read (errno text), when file < 0
    std::uintmax_t size = 0;  // bytes, also of a file too large to read
    bool tooLarge = false;   // more than the limit: not read
  };
  // Reads a regular file of at most `maxBytes` (checked before reading).
  Loaded load(const std::string& path, std::uintmax_t maxBytes);
  const SourceFile& file(int index) const { return *files_.at(static_cast<std::size_t>(index)); }

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace beltc

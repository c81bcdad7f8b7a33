// The text of a generated program, written a line at a time: each line at
// the writer's indentation (what a block holds is indented), `//` comments
// wrapped within the width, lists broken where the next item would pass it.
// The emitter (emit.cpp) and the model printer (print_cpp.cpp) write
// through it; no text is aligned by hand.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace beltc::codegen {

// The longest line of generated code.
inline constexpr int kWidth = 100;

std::string spaces(int n);

class CppWriter {
 public:
  // `text` at the current indentation; the lines after its first (an
  // expression laid out for this indentation) are taken as they are. No
  // text: an empty line.
  void line(std::string_view text = {});
  // `head` on a line, then what follows indented by `by` until close().
  void open(std::string_view head, int by = 2);
  // Back to the indentation of the matching open(), and `tail` on a line.
  void close(std::string_view tail = "}");
  // What follows indented by `by` more (a case's statements), until outdent().
  void indent(int by = 2) { indent_ += by; }
  void outdent(int by = 2) { indent_ -= by; }
  // An access specifier (" public:"): one column in from the class.
  void access(std::string_view text);
  // A `//` comment, its words wrapped within the width (control characters
  // escaped: a newline in a file name would end the comment).
  void comment(std::string_view text);
  // `head`, the items joined by ", ", then `tail`: on one line if that fits,
  // else broken before each item that would pass the width, the continuation
  // lines aligned under the first item.
  void list(std::string_view head, const std::vector<std::string>& items, std::string_view tail);
  // The column the next line's text starts at.
  int column() const { return indent_; }
  const std::string& text() const { return out_; }

 private:
  std::string out_;
  int indent_ = 0;
  std::vector<int> opened_;  // the indentation each open() added
};

// The lines of a `//` comment of `text` from column `indent`, wrapped
// within the width.
std::vector<std::string> commentLines(int indent, std::string_view text);

}  // namespace beltc::codegen

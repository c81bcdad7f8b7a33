#include "codegen/cpp_writer.hpp"

#include "codegen/emitter.hpp"

namespace beltc::codegen {

std::string spaces(int n) {
  return std::string(static_cast<std::size_t>(n), ' ');
}

void CppWriter::line(std::string_view text) {
  if (!text.empty()) out_ += spaces(indent_);
  out_ += text;
  out_ += '\n';
}

void CppWriter::open(std::string_view head, int by) {
  line(head);
  opened_.push_back(by);
  indent_ += by;
}

void CppWriter::close(std::string_view tail) {
  indent_ -= opened_.back();
  opened_.pop_back();
  line(tail);
}

void CppWriter::access(std::string_view text) {
  out_ += spaces(indent_ - 2);
  out_ += text;
  out_ += '\n';
}

std::vector<std::string> commentLines(int indent, std::string_view text) {
  std::vector<std::string> lines;
  const std::string words = commentText(std::string(text));
  std::string line;
  std::size_t start = 0;
  while (start < words.size()) {
    std::size_t end = words.find(' ', start);
    if (end == std::string::npos) end = words.size();
    const std::string word = words.substr(start, end - start);
    if (!line.empty() && indent + 3 + static_cast<int>(line.size() + 1 + word.size()) > kWidth) {
      lines.push_back("// " + line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) lines.push_back("// " + line);
  return lines;
}

void CppWriter::comment(std::string_view text) {
  for (const std::string& l : commentLines(indent_, text)) line(l);
}

void CppWriter::list(std::string_view head, const std::vector<std::string>& items,
                     std::string_view tail) {
  std::string text(head);
  const int hanging = indent_ + static_cast<int>(head.size());
  int at = hanging;  // the current line's length
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() ? "," : "");
    const int needed = static_cast<int>(item.size()) + (i > 0 ? 1 : 0) +
                       (i + 1 == items.size() ? static_cast<int>(tail.size()) : 0);
    if (i > 0 && at + needed > kWidth) {
      text += "\n" + spaces(hanging);
      at = hanging;
    } else if (i > 0) {
      text += " ";
      ++at;
    }
    text += item;
    at += static_cast<int>(item.size());
  }
  line(text + std::string(tail));
}

}  // namespace beltc::codegen

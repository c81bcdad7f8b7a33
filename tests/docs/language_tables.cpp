// docs/language.md's property tables against the schemas they are printed
// from: `language_tables --check FILE` fails (exit 1, with a diff hint) when
// a table differs, `language_tables --write FILE` prints them anew
// (scripts/update-golden).
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "compiler/elements/element.hpp"

int main(int argc, char** argv) {
  const std::string mode = argc == 3 ? argv[1] : "";
  if (mode != "--check" && mode != "--write") {
    std::cerr << "usage: language_tables --check|--write docs/language.md\n";
    return 2;
  }
  const std::string path = argv[2];
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": cannot be read\n";
    return 2;
  }
  std::ostringstream read;
  read << in.rdbuf();
  const std::string document = read.str();
  std::string printed;
  try {
    printed = beltc::elements::withPropertyTables(document);
  } catch (const std::exception& e) {
    std::cerr << path << ": " << e.what() << "\n";
    return 2;
  }
  if (mode == "--write") {
    if (printed == document) return 0;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << printed;
    out.close();
    if (!out) {
      std::cerr << path << ": cannot be written\n";
      return 2;
    }
    return 0;
  }
  if (printed == document) return 0;
  std::cerr << path << ": its property tables differ from the schemas of compiler/elements; "
            << "run scripts/update-golden and review the diff\n";
  return 1;
}

// The property tables of docs/language.md, printed from the schemas. The
// document marks each table with `<!-- properties: ID -->` ... `<!-- end -->`
// (ID a DocumentedSchema's id, or `ranges` for the values that can be meant);
// everything outside the marks is the document's own.
#include <stdexcept>

#include "compiler/elements/element.hpp"

namespace beltc::elements {

namespace {

const char* const kOpen = "<!-- properties: ";
const char* const kClose = "<!-- end -->";

// | belt `EA` | 0.1 to 1e5 kN |, for every property whose range is limited,
// each key once per declaration kind.
std::string rangeTable() {
  std::string text = "| quantity | range |\n|---|---|\n";
  for (const DeclarationKind& kind : declarationKinds()) {
    std::set<std::string> listed;
    for (const DocumentedSchema& d : kind.schemas)
      for (const PropertySchema& p : d.schema->properties) {
        if (d.variant != p.variant || !p.bound().limited()) continue;
        if (!listed.insert(p.key).second) continue;
        text +=
            "| " + d.schema->title + " `" + p.key + "` | " + p.bound().rangeText(" to ") + " |\n";
      }
  }
  return text;
}

std::string table(const std::string& id) {
  if (id == "ranges") return rangeTable();
  for (const DeclarationKind& kind : declarationKinds())
    for (const DocumentedSchema& d : kind.schemas)
      if (d.id == id) return propertyTable(*d.schema, d.variant);
  throw std::runtime_error("no schema `" + id + "` for a property table");
}

}  // namespace

std::string withPropertyTables(std::string_view document) {
  std::string text;
  std::size_t at = 0;
  for (;;) {
    const std::size_t open = document.find(kOpen, at);
    if (open == std::string_view::npos) break;
    const std::size_t idEnd = document.find(" -->\n", open);
    const std::size_t close = document.find(kClose, open);
    if (idEnd == std::string_view::npos || close == std::string_view::npos || close < idEnd)
      throw std::runtime_error("a property table's mark is not closed");
    const std::string id(document.substr(open + std::string_view(kOpen).size(),
                                         idEnd - open - std::string_view(kOpen).size()));
    text += document.substr(at, idEnd + 5 - at);
    text += table(id);
    at = close;
  }
  text += document.substr(at);
  return text;
}

}  // namespace beltc::elements

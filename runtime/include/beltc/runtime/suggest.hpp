// "Did you mean ...?" for misspelt names and keys.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace beltc::rt {

// The candidate closest to `word` by edit distance, if it is close enough to
// be a plausible typo; otherwise empty.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

// ", did you mean `x`?" or "".
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

// "A, B and C": names as a message lists them.
std::string listed(const std::vector<std::string>& names);

// "; did you mean `x`?" if `word` is a typo of one of `names`, else "; it has
// A, B and C" (`what` names the owner: "it has"), or "" for no names.
std::string meantOrListed(std::string_view word, const std::vector<std::string>& names,
                          std::string_view what);

}  // namespace beltc::rt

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

}  // namespace beltc::rt

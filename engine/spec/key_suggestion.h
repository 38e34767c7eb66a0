#pragma once
// "Did you mean ...?" for misspelt keys and words.

#include <string>
#include <string_view>
#include <vector>

namespace auvsim {

// The candidate closest to `word` by edit distance (case-insensitive, adjacent transpositions
// count once) if it is close enough to be a plausible typo, else an empty string.
std::string ClosestWord(std::string_view word, const std::vector<std::string_view>& candidates);

// " (did you mean 'x'?)" or "".
std::string DidYouMean(std::string_view word, const std::vector<std::string_view>& candidates);

// "a, b, c"
std::string JoinWords(const std::vector<std::string_view>& words);

}  // namespace auvsim

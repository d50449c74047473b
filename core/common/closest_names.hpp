#pragma once
// Suggestions for a misspelt name: the valid names nearest to it by optimal string alignment
// distance (insertions, deletions, substitutions and swaps of neighbouring letters each cost 1).

#include <string>
#include <vector>

namespace gaitopt {

/// The closest of `choices` to `word` if it is a plausible typo (at most one edit per three
/// letters), else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& choices);

/// Up to `count` of `choices` near `word`, nearest first: the plausible typos of it within one
/// edit of the nearest and, for a word of four letters or more, the choices that hold it whole
/// ("print_timing" → "print_timing_statistics").
std::vector<std::string> closest_matches(const std::string& word,
                                         const std::vector<std::string>& choices, std::size_t count);

}  // namespace gaitopt

#pragma once
// "Did you mean ...?" for keywords, strategies, body, joint and frame names.
#include <string>
#include <string_view>
#include <vector>

namespace ukemi {

/// Edit distance (insertions, deletions, substitutions, adjacent transpositions), ignoring case.
int EditDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a likely typo
/// (distance ≤ max(1, (|word| + 1) / 3) and < |word|); "" otherwise. Ties go to the earlier
/// candidate.
std::string Suggest(std::string_view word, const std::vector<std::string>& candidates);

/// A hint for an unknown name: "did you mean 'x'?", followed (or replaced, when there is no close
/// candidate) by "<what>: a, b, c" when there are at most `max_listed` candidates.
/// `what` is e.g. "known strategies". Empty when there is nothing useful to say.
std::string NameHint(std::string_view word, const std::vector<std::string>& candidates,
                     std::string_view what, size_t max_listed = 12);

/// "did you mean 'x'?" when there is a close candidate, else "<what>: a, b, c".
std::string SuggestOrList(std::string_view word, const std::vector<std::string>& candidates,
                          std::string_view what);

/// "a, b, c".
std::string JoinNames(const std::vector<std::string>& names, std::string_view sep = ", ");

}  // namespace ukemi

#include "dsl/suggest.h"

#include <algorithm>
#include <cctype>

namespace ukemi {

int EditDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance over three rolling rows.
  const size_t n = a.size(), m = b.size();
  std::vector<int> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
  auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::string Suggest(std::string_view word, const std::vector<std::string>& candidates) {
  // Close enough to be a typo, and not a replacement of every letter ("x" is no "a").
  const int limit = std::min(std::max(1, static_cast<int>(word.size() + 1) / 3),
                             static_cast<int>(word.size()) - 1);
  int best = limit + 1;
  std::string out;
  for (const std::string& c : candidates) {
    if (c == word) continue;
    const int d = EditDistance(word, c);
    if (d < best) {
      best = d;
      out = c;
    }
  }
  return out;
}

std::string JoinNames(const std::vector<std::string>& names, std::string_view sep) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += sep;
    out += n;
  }
  return out;
}

std::string NameHint(std::string_view word, const std::vector<std::string>& candidates,
                     std::string_view what, size_t max_listed) {
  std::string hint;
  const std::string s = Suggest(word, candidates);
  if (!s.empty()) hint = "did you mean '" + s + "'?";
  if (!candidates.empty() && candidates.size() <= max_listed) {
    if (!hint.empty()) hint += ' ';
    hint += std::string(what) + ": " + JoinNames(candidates);
  }
  return hint;
}

std::string SuggestOrList(std::string_view word, const std::vector<std::string>& candidates,
                          std::string_view what) {
  const std::string s = Suggest(word, candidates);
  if (!s.empty()) return "did you mean '" + s + "'?";
  if (candidates.empty()) return {};
  return std::string(what) + ": " + JoinNames(candidates);
}

}  // namespace ukemi

// SPDX-License-Identifier: Apache-2.0
#include "core/suggest.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace clay {

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

size_t editDistance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  // Three rows suffice for the optimal-string-alignment distance.
  std::vector<size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (size_t j = 0; j <= m; ++j) prev[j] = j;
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

size_t boundedEditDistance(std::string_view a, std::string_view b, size_t limit) {
  const size_t n = a.size(), m = b.size();
  const size_t over = limit + 1;
  if ((n > m ? n - m : m - n) > limit) return over;
  auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  // Only cells with |i - j| <= limit can hold a distance <= limit (Ukkonen's band). Each
  // row is computed over its band alone, with "over" on either side of it, so the work is
  // n times the band; a row whose band is all over the limit ends the search.
  std::vector<size_t> prev2(m + 2, over), prev(m + 2, over), cur(m + 2, over);
  for (size_t j = 0; j <= std::min(m, limit); ++j) prev[j] = j;
  for (size_t i = 1; i <= n; ++i) {
    const size_t lo = i > limit ? i - limit : 1, hi = std::min(m, i + limit);
    cur[lo - 1] = lo == 1 && i <= limit ? i : over;
    size_t best = cur[lo - 1];
    for (size_t j = lo; j <= hi; ++j) {
      const size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      size_t d = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        d = std::min(d, prev2[j - 2] + 1);
      }
      cur[j] = std::min(d, over);
      best = std::min(best, cur[j]);
    }
    cur[hi + 1] = over;
    if (best > limit) return over;
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::optional<std::string> nearestName(std::string_view name,
                                       const std::vector<std::string>& candidates) {
  const size_t limit = std::max<size_t>(2, std::min<size_t>(name.size(), 24) / 3);
  std::optional<std::string> best;
  size_t bestDistance = limit + 1;
  for (const auto& c : candidates) {
    if (bestDistance == 0) break;  // an exact match cannot be beaten
    // Bounded by the best so far: only a closer candidate matters.
    const size_t d = boundedEditDistance(name, c, bestDistance - 1);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string abbreviate(std::string_view text, size_t maxChars) {
  if (text.size() <= maxChars) return std::string(text);
  return std::string(text.substr(0, maxChars)) + "...";
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
  if (auto n = nearestName(name, candidates)) {
    return fmt::format("; did you mean '{}'?", abbreviate(*n));
  }
  return {};
}

}  // namespace clay

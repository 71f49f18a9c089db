// SPDX-License-Identifier: Apache-2.0
// "Did you mean" suggestions for unknown names in scripts and on the command line.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clay {

/// True if a and b are equal ignoring ASCII case.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

/// Edit distance (insertions, deletions, substitutions, adjacent transpositions), ignoring
/// case.
size_t editDistance(std::string_view a, std::string_view b);

/// editDistance(a, b) if it is at most `limit`, else limit + 1, in O(min(|a|, |b|) ·
/// limit) time: only the band of the table within `limit` of its diagonal is computed,
/// and the computation stops at the first row that is all over the limit.
size_t boundedEditDistance(std::string_view a, std::string_view b, size_t limit);

/// The candidate closest to `name`, if it is close enough to be a plausible typo
/// (distance at most max(2, min(|name|, 24) / 3)); ties go to the earliest candidate.
/// Each comparison is bounded (boundedEditDistance), so N long names cost N·L, not N·L².
std::optional<std::string> nearestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

/// `text` cut to at most `maxChars` characters with "..." appended, for quoting user
/// input in messages.
std::string abbreviate(std::string_view text, size_t maxChars = 64);

/// "; did you mean 'x'?" for the nearest candidate, or "" when none is close.
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace clay

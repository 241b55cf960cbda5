// Rows of numbers from a bounded text file ('#' comments; spaces, tabs, commas or semicolons
// between numbers): the one reader behind profile, irregularity and PSD table files.
#pragma once
#include <string>
#include <vector>

namespace wri {

struct NumberRow {
  int line = 0;               ///< 1-based line in the file
  std::vector<double> values;  ///< at least one
};

/// Throws std::invalid_argument: "cannot open <what> '<path>'" (or the size limit's message),
/// "<what> '<path>' line N: 'tok' is not a number". With allowHeader, a line before the first
/// row that does not start with a number is skipped (a column header).
std::vector<NumberRow> readNumberRows(const std::string& path, const std::string& what, bool allowHeader);

}  // namespace wri

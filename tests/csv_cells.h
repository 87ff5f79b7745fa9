// The cells of one CSV line as the project writes them (a cell holding a comma, a quote or a
// line break is quoted, its quotes doubled; a trailing comma is an empty last cell), for tests
// that read evaluation, learning and trial files.
#pragma once

#include <string>
#include <vector>

namespace causact::testing {

inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (line.empty()) cells.clear();
  return cells;
}

}  // namespace causact::testing

// The cells of one CSV line as the project writes them (no quoting inside cells; a trailing
// comma is an empty last cell), for tests that read evaluation, learning and trial files.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace causact::testing {

inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace causact::testing

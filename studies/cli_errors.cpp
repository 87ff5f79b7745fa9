#include "studies/cli_errors.h"

#include <cmath>
#include <sstream>

namespace causact {

BadInput asFlagError(const std::invalid_argument& specError) {
  const std::string text = specError.what();
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0) return BadInput(text);
  std::string flag = "--" + text.substr(0, colon);
  for (char& ch : flag)
    if (ch == ' ') ch = '-';
  return BadInput(flag + text.substr(colon));
}

std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    // allow surrounding blanks only
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw BadInput(what + ": '" + item + "' is not a number (in '" + text + "')");
    values.push_back(v);
  }
  if (!text.empty() && text.back() == ',')
    throw BadInput(what + ": trailing comma in '" + text + "'");
  if (values.size() != count)
    throw BadInput(what + ": expected " + std::to_string(count) + " comma-separated numbers, got '" +
                   text + "'");
  return values;
}

}  // namespace causact

// Quoting for /bin/sh: the plot scripts' command lines and a sweep's run lines.
#pragma once

#include <string>

namespace causact {

/// `text` in single quotes, its own single quotes escaped, as one sh word.
std::string shellQuote(const std::string& text);

}  // namespace causact

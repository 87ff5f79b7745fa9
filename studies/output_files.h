// Writing results without clobbering anything (docs/cli.md, "Exit codes, and outputs
// never overwritten").
#pragma once

#include <string>

namespace causact {

/// Fails unless `dir` is absent or an empty directory.
/// @throws BadInput naming `option` and the directory.
void requireFreshDirectory(const std::string& dir, const std::string& option = "--out");

/// Fails unless `path` ends in `extension` (".png"), its directory exists, and it does not
/// exist yet (or `overwrite`).
/// @throws BadInput naming `option` and what is wrong.
void requireNewFile(const std::string& path, const std::string& extension, bool overwrite,
                    const std::string& option = "--out");

/// Writes `text` to `path` through `path`.partial and a rename, so the file
/// appears only when complete.
/// @throws std::runtime_error if it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace causact

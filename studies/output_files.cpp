#include "studies/output_files.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "studies/cli_errors.h"

namespace causact {

namespace fs = std::filesystem;

void requireFreshDirectory(const std::string& dir, const std::string& option) {
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw BadInput(option + ": '" + dir + "' exists and is not an empty directory");
}

void requireNewFile(const std::string& path, const std::string& extension, bool overwrite,
                    const std::string& option) {
  const fs::path p(path);
  if (p.extension() != extension)
    throw BadInput(option + ": '" + path + "' must end in " + extension);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw BadInput(option + ": directory '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw BadInput(option + ": no permission to write in '" + dir.string() + "'");
  if (fs::exists(p) && !overwrite)
    throw BadInput(option + ": '" + path + "' exists; pass --overwrite to replace it");
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  std::ofstream f(tmp, std::ios::binary);
  f << text;
  f.close();  // the last bytes reach the file here: a full disk fails at close, not at <<
  if (!f) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path + " (disk full, or no permission?)");
  }
  fs::rename(tmp, path);
}

}  // namespace causact

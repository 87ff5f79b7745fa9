#include "studies/staged_directory.h"

#include <unistd.h>

#include <stdexcept>
#include <system_error>

#include "studies/cli_errors.h"

namespace causact {

namespace fs = std::filesystem;

namespace {

/// `dir` without trailing separators ("runs/a/" → "runs/a"), so that a suffix names a sibling.
fs::path withoutTrailingSeparator(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  return p;
}

}  // namespace

fs::path incompletePath(const std::string& dir) {
  fs::path p = withoutTrailingSeparator(dir);
  return p.replace_filename(p.filename().string() + ".incomplete");
}

void requireWritableDirectory(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw BadInput(option + ": a directory is required");
  const fs::path p = withoutTrailingSeparator(dir);
  if (p.filename() == "." || p.filename() == "..")
    throw BadInput(option + ": '" + dir + "' names no new directory");
  std::error_code ec;
  const fs::file_status status = fs::status(p, ec);
  if (fs::exists(status) && !(fs::is_directory(status) && fs::is_empty(p, ec)))
    throw BadInput(option + ": '" + dir + "' exists and is not an empty directory");
  const fs::path staging = incompletePath(dir);
  if (fs::exists(fs::symlink_status(staging, ec)))
    throw BadInput(option + ": '" + staging.string() + "' exists: a run into '" + dir +
                   "' was stopped before it finished; remove it (or resume it, for curriculum "
                   "and train: docs/cli.md, \"Resuming\")");
  // the nearest existing ancestor must be a directory we may write in
  fs::path parent = fs::absolute(p, ec).parent_path();
  while (!parent.empty() && !fs::exists(fs::status(parent, ec)) && parent != parent.root_path())
    parent = parent.parent_path();
  if (!fs::is_directory(parent, ec))
    throw BadInput(option + ": cannot create '" + dir + "': '" + parent.string() +
                   "' is not a directory");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw BadInput(option + ": cannot create '" + dir + "': no permission to write in '" +
                   parent.string() + "'");
}

StagedDirectory::StagedDirectory(const std::string& dir, const std::string& option)
    : final_(withoutTrailingSeparator(dir)), staging_(incompletePath(dir)) {
  requireWritableDirectory(dir, option);
  std::error_code ec;
  if (final_.has_parent_path()) fs::create_directories(final_.parent_path(), ec);
  if (!ec) fs::create_directory(staging_, ec);
  if (ec)
    throw BadInput(option + ": cannot create '" + staging_.string() + "': " + ec.message());
}

StagedDirectory StagedDirectory::resume(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw BadInput(option + ": a directory is required");
  StagedDirectory d;
  d.final_ = withoutTrailingSeparator(dir);
  d.staging_ = incompletePath(dir);
  if (d.final_.extension() == ".incomplete") {  // named by its staging name
    d.staging_ = d.final_;
    d.final_.replace_extension();
  }
  d.committed_ = true;  // a resumed run that fails keeps what the stopped one wrote
  std::error_code ec;
  if (fs::exists(d.final_, ec))
    throw BadInput(option + ": '" + d.final_.string() + "' exists: that run is complete");
  if (!fs::is_directory(d.staging_, ec))
    throw BadInput(option + ": no stopped run to resume: '" + d.staging_.string() +
                   "' does not exist");
  return d;
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedDirectory::commit() {
  committed_ = true;  // from here on the files are kept, renamed or not
  std::error_code ec;
  fs::rename(staging_, final_, ec);  // rename(2): replaces an empty directory
  if (ec)
    throw std::runtime_error("cannot rename '" + staging_.string() + "' to '" + final_.string() +
                             "': " + ec.message());
}

}  // namespace causact

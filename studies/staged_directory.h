// An output directory that is complete or visibly incomplete (docs/outputs.md, "Complete or
// incomplete"): its files are written under `<dir>.incomplete`, which is renamed to `<dir>`
// once every file is in it. A run that is killed leaves `<dir>.incomplete`, never a `<dir>`
// that a reader could take for a finished one; a run that fails removes what it wrote.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

namespace causact {

/// `<dir>.incomplete`: where a run into `dir` writes until it is whole.
std::filesystem::path incompletePath(const std::string& dir);

/// Fails unless `dir` could be created now, before any work: not empty text; absent or an
/// empty directory; no `<dir>.incomplete` left by a stopped run; and a parent in which a
/// directory can be made (created if missing).
/// @throws BadInput naming `option` and what is wrong.
void requireWritableDirectory(const std::string& dir, const std::string& option = "--out");

class StagedDirectory {
 public:
  /// requireWritableDirectory(dir, option), then creates `<dir>.incomplete`.
  /// @throws BadInput naming `option` if it cannot be made.
  explicit StagedDirectory(const std::string& dir, const std::string& option = "--out");
  /// Takes over the `<dir>.incomplete` a stopped run left, to finish it (`dir` may also name
  /// it by that name). If the resumed run fails too, its files are kept.
  /// @throws BadInput naming `option` if there is none, or `dir` exists already.
  static StagedDirectory resume(const std::string& dir, const std::string& option = "--resume");
  /// Not committed: removes `<dir>.incomplete` and everything in it.
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  StagedDirectory(StagedDirectory&& o) noexcept
      : final_(std::move(o.final_)), staging_(std::move(o.staging_)), committed_(o.committed_) {
    o.committed_ = true;  // the moved-from object removes nothing
  }

  /// Where the files go until commit(): `<dir>.incomplete`.
  const std::filesystem::path& path() const { return staging_; }
  /// Renames `<dir>.incomplete` to `<dir>` (replacing an empty `<dir>`).
  /// @throws std::runtime_error if the rename fails (the files stay under `<dir>.incomplete`).
  void commit();
  /// Leaves `<dir>.incomplete` in place when this object goes (a stopped run, to resume).
  void keep() { committed_ = true; }

 private:
  StagedDirectory() = default;
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace causact

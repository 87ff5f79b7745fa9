// Output directories are complete or visibly incomplete: written under DIR.incomplete and
// renamed to DIR when whole; a run that fails removes what it wrote; a stopped run's
// DIR.incomplete, a non-empty DIR or a parent that is a file are refused before any work.
#include "studies/staged_directory.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "studies/cli_errors.h"

namespace causact {
namespace {

namespace fs = std::filesystem;

fs::path freshTemp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("causact_staged_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The BadInput message of making a StagedDirectory at `dir`, or "" if it was made.
std::string refusal(const std::string& dir) {
  try {
    StagedDirectory staged(dir);
  } catch (const BadInput& e) {
    return e.what();
  }
  return "";
}

TEST(StagedDirectory, FilesAppearUnderTheFinalNameOnlyWhenCommitted) {
  const fs::path root = freshTemp("commit");
  const fs::path out = root / "nested" / "run";
  {
    StagedDirectory staged(out.string());
    EXPECT_EQ(staged.path(), root / "nested" / "run.incomplete");
    EXPECT_TRUE(fs::is_directory(staged.path()));
    std::ofstream(staged.path() / "a.txt") << "a";
    EXPECT_FALSE(fs::exists(out));  // a reader cannot take it for a finished run
    staged.commit();
    EXPECT_FALSE(fs::exists(staged.path()));
  }
  EXPECT_TRUE(fs::exists(out / "a.txt"));  // kept after the object is gone
  // an empty directory of that name is replaced; a trailing separator names the same one
  const fs::path empty = root / "empty";
  fs::create_directory(empty);
  {
    StagedDirectory staged(empty.string() + "/");
    EXPECT_EQ(staged.path(), root / "empty.incomplete");
    std::ofstream(staged.path() / "b.txt") << "b";
    staged.commit();
  }
  EXPECT_TRUE(fs::exists(empty / "b.txt"));
  fs::remove_all(root);
}

TEST(StagedDirectory, ARunThatFailsRemovesWhatItWrote) {
  const fs::path root = freshTemp("fail");
  const fs::path out = root / "run";
  try {
    StagedDirectory staged(out.string());
    fs::create_directories(staged.path() / "models");
    std::ofstream(staged.path() / "models" / "model.causact") << "half";
    throw std::runtime_error("the simulation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(incompletePath(out.string())));
  EXPECT_TRUE(fs::is_empty(root));
  fs::remove_all(root);
}

TEST(StagedDirectory, BadPathsAreRefusedBeforeAnyWorkNamingTheOption) {
  const fs::path root = freshTemp("refuse");
  EXPECT_NE(refusal("").find("--out: a directory is required"), std::string::npos);
  const fs::path full = root / "full";
  fs::create_directory(full);
  std::ofstream(full / "x") << "x";
  EXPECT_NE(refusal(full.string()).find("exists and is not an empty directory"), std::string::npos);
  const fs::path file = root / "file";
  std::ofstream(file) << "x";
  EXPECT_NE(refusal(file.string()).find("exists and is not an empty directory"), std::string::npos);
  const std::string under = refusal((file / "out").string());
  EXPECT_NE(under.find("--out: cannot create"), std::string::npos) << under;
  EXPECT_NE(under.find("is not a directory"), std::string::npos) << under;
  // a stopped run's staging directory is named, and kept
  const fs::path stopped = root / "stopped";
  fs::create_directory(incompletePath(stopped.string()));
  std::ofstream(incompletePath(stopped.string()) / "learning_reach.csv") << "trial\n";
  const std::string e = refusal(stopped.string());
  EXPECT_NE(e.find("stopped.incomplete' exists"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(incompletePath(stopped.string()) / "learning_reach.csv"));
  EXPECT_FALSE(fs::exists(stopped));
  EXPECT_NE(refusal(".").find("names no new directory"), std::string::npos);
  EXPECT_NE(refusal("..").find("names no new directory"), std::string::npos);
  // nothing refused was created or changed
  EXPECT_FALSE(fs::exists(root / "file.incomplete"));
  EXPECT_FALSE(fs::exists(root / "full.incomplete"));
  EXPECT_EQ(std::distance(fs::directory_iterator(full), fs::directory_iterator()), 1);
  fs::remove_all(root);
}

}  // namespace
}  // namespace causact

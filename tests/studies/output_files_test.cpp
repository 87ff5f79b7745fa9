// Files appear complete or not at all: a write that fails (here a file-size limit, as a full
// disk would) leaves neither the file nor its .partial behind, and an existing file is kept.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "studies/output_files.h"

namespace causact {
namespace {

namespace fs = std::filesystem;

TEST(OutputFiles, AFailedWriteLeavesNothingBehind) {
  const fs::path dir = fs::temp_directory_path() / ("causact_output_files_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "big.txt";
  // a large text fails while it is written; a small one only when the file is closed (its
  // bytes wait in the stream's buffer until then)
  for (const auto& [limitBytes, textBytes] : {std::pair<rlim_t, std::size_t>{64 * 1024, 1 << 20},
                                             std::pair<rlim_t, std::size_t>{1024, 4096}}) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // a limit on any file this process writes; writes past it fail with EFBIG
      signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{limitBytes, limitBytes};
      setrlimit(RLIMIT_FSIZE, &limit);
      try {
        writeFileAtomically(path.string(), std::string(textBytes, 'x'));
      } catch (const std::runtime_error&) {
        _exit(0);  // refused, as it should be
      }
      _exit(1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "the failed write of " << textBytes << " bytes was not reported";
    EXPECT_FALSE(fs::exists(path)) << textBytes;
    EXPECT_FALSE(fs::exists(dir / "big.txt.partial")) << textBytes;
  }
  // a write that succeeds replaces the file whole
  writeFileAtomically(path.string(), "complete\n");
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "complete");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace causact

// Saving keeps what it replaces intact in every other way (a symbolic link
// stays a link, the file mode stays), inputs are read only from regular
// files of bounded size, and outputs go only where the user allowed
// (issue 14, classes 4 and 8, untrusted workspaces).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "temp_dir_test.h"
#include "voxflow/io/atomic_file.h"
#include "voxflow/graph/evaluation_context.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/io/regular_file.h"

using namespace voxflow;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

mode_t modeOf(const std::filesystem::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0);
  return st.st_mode & 07777;
}

class DurableFiles : public test::TempDirTest {};

}  // namespace

TEST_F(DurableFiles, SavingThroughASymlinkUpdatesItsTargetAndKeepsTheLink) {
  std::filesystem::create_directories(dir_ / "real");
  write("real/workspace.json", "old");
  std::filesystem::create_symlink("real/workspace.json", dir_ / "link.json");
  writeFileAtomically(dir_ / "link.json", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(std::filesystem::symlink_status(dir_ / "link.json")));
  EXPECT_EQ(read(dir_ / "real/workspace.json"), "new");
  // No temporary file is left next to either.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_ / "real"), {}), 1);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 2);
}

TEST_F(DurableFiles, ADanglingLinkCreatesItsTarget) {
  std::filesystem::create_symlink("target.png", dir_ / "link.png");
  writeFileAtomically(dir_ / "link.png", "data");
  EXPECT_TRUE(std::filesystem::is_symlink(std::filesystem::symlink_status(dir_ / "link.png")));
  EXPECT_EQ(read(dir_ / "target.png"), "data");
}

TEST_F(DurableFiles, ALinkLoopIsAnError) {
  std::filesystem::create_symlink("b", dir_ / "a");
  std::filesystem::create_symlink("a", dir_ / "b");
  EXPECT_THROW(writeFileAtomically(dir_ / "a", "x"), std::runtime_error);
}

TEST_F(DurableFiles, TheModeOfTheReplacedFileIsKept) {
  const auto file = write("private.json", "old");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  writeFileAtomically(file, "new");
  EXPECT_EQ(modeOf(file), 0600u);
  ASSERT_EQ(::chmod(file.c_str(), 0754), 0);
  writeFileAtomically(file, "newer");
  EXPECT_EQ(modeOf(file), 0754u);
  EXPECT_EQ(read(file), "newer");
}

TEST_F(DurableFiles, ANewFileGetsTheUsualMode) {
  const mode_t mask = ::umask(022);
  writeFileAtomically(dir_ / "fresh.json", "x");
  ::umask(mask);
  EXPECT_EQ(modeOf(dir_ / "fresh.json"), 0644u);
}

TEST_F(DurableFiles, ARegularFileIsRead) {
  const auto file = write("w.json", "{\"a\": 1}");
  EXPECT_EQ(readRegularFile(file, "workspace file"), "{\"a\": 1}");
  EXPECT_FALSE(whyNotRegularFile(file, 100));
}

TEST_F(DurableFiles, AFifoIsRefusedWithoutWaitingForAWriter) {
  const auto fifo = dir_ / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    readRegularFile(fifo, "workspace file");
    FAIL() << "a FIFO was read";
  } catch (const FileReadError& e) {
    EXPECT_EQ(e.reason(), "not a regular file (a FIFO)");
    EXPECT_NE(std::string(e.what()).find(fifo.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(whyNotRegularFile(fifo, 100).value_or(""), "not a regular file (a FIFO)");
}

TEST_F(DurableFiles, DevicesAndFoldersAreRefused) {
  EXPECT_THROW(readRegularFile("/dev/zero", "workspace file"), FileReadError);
  EXPECT_EQ(whyNotRegularFile("/dev/zero", 100).value_or(""), "not a regular file (a character device)");
  EXPECT_EQ(whyNotRegularFile(dir_, 100).value_or(""), "not a regular file (a folder)");
  EXPECT_EQ(whyNotRegularFile(dir_ / "missing", 100).value_or(""), "no such file");
}

TEST_F(DurableFiles, AFileOverTheLimitIsRefusedBeforeItIsRead) {
  const auto file = write("big.json", std::string(3u << 20, ' '));
  try {
    readRegularFile(file, "workspace file", std::size_t(1) << 20);
    FAIL() << "a 3 MiB file was read with a 1 MiB limit";
  } catch (const FileReadError& e) {
    EXPECT_EQ(e.reason(), "too large: 3 MiB, the limit is 1 MiB");
  }
}

TEST_F(DurableFiles, OutputsGoOnlyIntoTheAllowedFolder) {
  std::filesystem::create_directories(dir_ / "out");
  OutputPolicy policy;
  policy.allowFolder(dir_ / "out");
  EXPECT_EQ(policy.resolve("mesh.obj"), std::filesystem::weakly_canonical(dir_ / "out/mesh.obj"));
  EXPECT_EQ(policy.resolve(dir_ / "out/sub/mesh.obj"), std::filesystem::weakly_canonical(dir_ / "out/sub/mesh.obj"));
  EXPECT_THROW(policy.resolve(dir_ / "elsewhere.obj"), OutputRefused);
  EXPECT_THROW(policy.resolve("../escape.obj"), OutputRefused);
  EXPECT_THROW(policy.resolve(dir_ / "out"), OutputRefused) << "the folder itself is not a file in it";
  EXPECT_THROW(policy.resolve(dir_ / "outside/x"), OutputRefused) << "a name that only starts like the folder";
  // A link inside the folder that points out of it.
  std::filesystem::create_symlink(dir_, dir_ / "out/up");
  EXPECT_THROW(policy.resolve("up/escape.obj"), OutputRefused);
  try {
    policy.resolve("/etc/passwd");
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("refusing to write '/etc/passwd'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos) << e.what();
  }
}

TEST_F(DurableFiles, AFileChosenInADialogMayBeWritten) {
  OutputPolicy policy;
  policy.allowFile(dir_ / "chosen.obj");
  EXPECT_EQ(policy.resolve(dir_ / "chosen.obj"), std::filesystem::weakly_canonical(dir_ / "chosen.obj"));
  EXPECT_THROW(policy.resolve(dir_ / "other.obj"), OutputRefused);
  EXPECT_THROW(policy.resolve("chosen.obj"), OutputRefused) << "a relative path has no folder to be in";
}

TEST_F(DurableFiles, WithoutAPolicyNothingMayBeWritten) {
  EvaluationContext ctx;
  EXPECT_THROW(checkedOutputPath(ctx, dir_ / "x.obj"), OutputRefused);
  OutputPolicy policy;
  policy.allowFolder(dir_);
  ctx.outputs = &policy;
  EXPECT_NO_THROW(checkedOutputPath(ctx, dir_ / "x.obj"));
}

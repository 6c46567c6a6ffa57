// Output files and folders exist completely or not at all; a place has one writer at a time.
#include "report/atomic_write.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ukemi {
namespace {
namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  fs::remove_all(dir);
  return dir;
}

TEST(AtomicWriteTest, CreatesFoldersAndReplacesContent) {
  const std::string path = FreshDir("atomic_write_a") + "/x/y/out.txt";
  WriteFileAtomically(path, "first");
  EXPECT_EQ(Read(path), "first");
  WriteFileAtomically(path, "second");
  EXPECT_EQ(Read(path), "second");
  EXPECT_FALSE(fs::exists(TemporaryPathFor(path)));
}

TEST(AtomicWriteTest, FailureMidWriteLeavesNoPartialFile) {
  const std::string dir = FreshDir("atomic_write_b");
  const std::string path = dir + "/out.csv";
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << std::string(1 << 20, 'x');
                                     throw std::runtime_error("injected");
                                   }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicWriteTest, FailureKeepsThePreviousFile) {
  const std::string path = FreshDir("atomic_write_c") + "/out.json";
  WriteFileAtomically(path, "{}");
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << "{\"half\":";
                                     throw std::runtime_error("injected");
                                   }),
               std::runtime_error);
  EXPECT_EQ(Read(path), "{}");
  EXPECT_FALSE(fs::exists(TemporaryPathFor(path)));
}

TEST(AtomicWriteTest, UnwritableTargetThrowsNamingThePath) {
  const std::string dir = FreshDir("atomic_write_d");
  fs::create_directories(dir + "/target_is_a_folder");
  try {
    WriteFileAtomically(dir + "/target_is_a_folder", "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("target_is_a_folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(TemporaryPathFor(dir + "/target_is_a_folder")));
}

TEST(AtomicWriteTest, FailureSaysWhy) {
  const std::string dir = FreshDir("atomic_write_e");
  fs::create_directories(dir);
  std::ofstream(dir + "/file") << "x";
  try {
    WriteFileAtomically(dir + "/file/out.json", "{}");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
}

/// The pid of a process that has ended.
long DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

TEST(TemporaryName, ParsesThePid) {
  long pid = 0;
  EXPECT_TRUE(IsTemporaryName("summary.json.tmp.123", pid));
  EXPECT_EQ(pid, 123);
  EXPECT_TRUE(IsTemporaryName("run.tmp.77.old", pid));
  EXPECT_EQ(pid, 77);
  EXPECT_TRUE(IsTemporaryName("run.tmp.77.2", pid));
  EXPECT_FALSE(IsTemporaryName("run.tmp.", pid));
  EXPECT_FALSE(IsTemporaryName("run.tmp.x1", pid));
  EXPECT_FALSE(IsTemporaryName(".tmp.12", pid));
  EXPECT_FALSE(IsTemporaryName("summary.json", pid));
}

TEST(RemoveStaleTemporaries, OnlyThoseOfDeadProcesses) {
  const std::string dir = FreshDir("atomic_write_stale");
  const std::string dead = std::to_string(DeadPid());
  const std::string alive = std::to_string(getppid());
  for (const std::string& name :
       {"run.tmp." + dead, "run.tmp." + dead + ".old", "run.tmp." + alive, "other.tmp." + dead})
    fs::create_directories(dir + "/" + name + "/x");
  std::ofstream(dir + "/run.json.tmp." + dead) << "x";  // Another target's.
  RemoveStaleTemporaries(dir + "/run");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"other.tmp." + dead, "run.json.tmp." + dead,
                                            "run.tmp." + alive}));
}

TEST(StagedFolder, CommitPutsTheFolderInPlaceWhole) {
  const std::string dir = FreshDir("atomic_write_staged");
  const std::string target = dir + "/x/run";
  {
    StagedFolder stage(target);
    EXPECT_EQ(stage.path(), TemporaryPathFor(target));
    WriteFileAtomically(stage.path() + "/a.txt", "first");
    WriteFileAtomically(stage.path() + "/old_only.txt", "old");
    EXPECT_FALSE(fs::exists(target));
    stage.Commit();
  }
  {
    StagedFolder stage(target);
    WriteFileAtomically(stage.path() + "/a.txt", "second");
    EXPECT_EQ(Read(target + "/a.txt"), "first");  // Not in place before the commit.
    stage.Commit();
  }
  EXPECT_EQ(Read(target + "/a.txt"), "second");
  EXPECT_FALSE(fs::exists(target + "/old_only.txt"));  // Replaced as a whole, not mixed.
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir + "/x"))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"run"});
}

TEST(StagedFolder, WithoutCommitNothingChanges) {
  const std::string dir = FreshDir("atomic_write_uncommitted");
  const std::string target = dir + "/run";
  fs::create_directories(target);
  std::ofstream(target + "/keep.txt") << "keep";
  {
    StagedFolder stage(target);
    WriteFileAtomically(stage.path() + "/new.txt", "new");
    StagedFolder other(target);  // Another thread's: its own folder.
    EXPECT_NE(other.path(), stage.path());
  }
  EXPECT_EQ(Read(target + "/keep.txt"), "keep");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"run"});
  const std::string shown =
      StagedFolder(target).Shown("cannot write '" + TemporaryPathFor(target) + "/a.csv'");
  EXPECT_EQ(shown, "cannot write '" + target + "/a.csv'");
}

TEST(StagedFolder, RemovesStaleTemporariesOfItsTarget) {
  const std::string dir = FreshDir("atomic_write_staged_stale");
  const std::string stale = dir + "/run.tmp." + std::to_string(DeadPid());
  fs::create_directories(stale);
  StagedFolder stage(dir + "/run");
  EXPECT_FALSE(fs::exists(stale));
}

TEST(PathLock, RefusesASecondProcessAndIsSharedWithinOne) {
  const std::string dir = FreshDir("atomic_write_lock");
  fs::create_directories(dir);
  std::string error;
  std::shared_ptr<PathLock> lock = PathLock::TryLock(dir + "/run", error);
  ASSERT_TRUE(lock) << error;
  EXPECT_TRUE(fs::exists(dir + "/run.lock"));
  EXPECT_EQ(PathLock::TryLock(dir + "/run", error), lock);  // This process holds it already.
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  if (child == 0) {
    // A fresh process: the lock is held by another.
    std::string child_error;
    const bool locked = PathLock::TryLock(dir + "/run", child_error) != nullptr;
    const std::string said = (locked ? "locked" : "refused: ") + child_error;
    if (write(pipe_fds[1], said.data(), said.size()) < 0) _exit(2);
    _exit(0);
  }
  close(pipe_fds[1]);
  char buffer[512] = {};
  const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer - 1);
  close(pipe_fds[0]);
  waitpid(child, nullptr, 0);
  const std::string said(buffer, n > 0 ? static_cast<size_t>(n) : 0);
  EXPECT_NE(said.find("refused: '" + dir + "/run' is being written by another process (pid " +
                      std::to_string(getpid())),
            std::string::npos)
      << said;
  lock.reset();
  EXPECT_FALSE(fs::exists(dir + "/run.lock"));  // Released and removed.
  EXPECT_TRUE(PathLock::TryLock(dir + "/run", error)) << error;
}

TEST(PathLock, AnUnwritablePlaceSaysWhy) {
  const std::string dir = FreshDir("atomic_write_lock_file");
  fs::create_directories(dir);
  std::ofstream(dir + "/file") << "x";
  std::string error;
  EXPECT_FALSE(PathLock::TryLock(dir + "/file/run", error));
  EXPECT_NE(error.find("Not a directory"), std::string::npos) << error;
}

}  // namespace
}  // namespace ukemi

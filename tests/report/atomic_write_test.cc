// Output files exist completely or not at all.
#include "report/atomic_write.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

}  // namespace
}  // namespace ukemi

#pragma once
// The fixture every fault test shares: a fresh folder per test, the built `ukemi` started in it
// with its stdout and stderr to files there, and the waits a signal test needs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/process_output.h"

namespace ukemi::test {

/// `needle` in `text`, or a failure that prints both.
inline ::testing::AssertionResult Has(const std::string& text, const std::string& needle) {
  if (text.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << needle << "' not in:\n" << text;
}

class FaultFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("ukemi_" + std::string(info->test_suite_name()) + "_" + std::to_string(getpid()) + "_" +
            info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Writes `text` (any bytes) to `name` in the test folder; returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  /// Starts `ukemi ARGS` in the test folder (so that relative names print as given), its
  /// output to the folder's files stdout`tag` and stderr`tag`.
  pid_t Start(const std::vector<std::string>& args, const std::string& tag = "") const {
    const std::string out = (dir_ / ("stdout" + tag)).string();
    const std::string err = (dir_ / ("stderr" + tag)).string();
    const pid_t pid = fork();
    if (pid == 0) {
      if (chdir(dir_.c_str()) != 0) _exit(126);
      dup2(open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
      dup2(open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
      std::vector<char*> argv = {const_cast<char*>(UKEMI_EXE)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(UKEMI_EXE, argv.data());
      _exit(127);
    }
    return pid;
  }
  /// Waits for `pid`; its exit code, −1 if it did not exit normally.
  static int Wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// Sends `sig` to `pid` and waits for it.
  static int Stop(pid_t pid, int sig) {
    kill(pid, sig);
    return Wait(pid);
  }
  /// Runs `ukemi ARGS` to its end.
  ProcessResult Ukemi(const std::vector<std::string>& args, const std::string& tag = "") const {
    ProcessResult r;
    r.code = Wait(Start(args, tag));
    r.out = ReadWholeFile(dir_ / ("stdout" + tag));
    r.err = ReadWholeFile(dir_ / ("stderr" + tag));
    return r;
  }
  /// Waits for `path` to exist (at most 120 s).
  static void WaitFor(const std::filesystem::path& path) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!std::filesystem::exists(path) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  /// Waits until the process catches SIGTERM (its handlers are installed once the scenes are
  /// loaded, /proc/PID/status SigCgt; at most 20 s, then it goes on anyway), then lets the
  /// simulation start.
  static void LetItSimulate(pid_t pid) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      std::istringstream status(ReadWholeFile("/proc/" + std::to_string(pid) + "/status"));
      std::string line;
      unsigned long long caught = 0;
      while (std::getline(status, line))
        if (line.rfind("SigCgt:", 0) == 0) caught = std::stoull(line.substr(7), nullptr, 16);
      if (caught & (1ULL << (SIGTERM - 1))) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  }

  std::filesystem::path dir_;
};

}  // namespace ukemi::test

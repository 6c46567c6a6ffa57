#pragma once
// Helpers for tests that run a built binary through the shell: its exit code and output, shell
// quoting, reading a whole file.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ukemi::test {

/// What a child process did: exit code (-1 if it did not exit normally) and its output.
struct ProcessResult {
  int code = -1;
  std::string out, err;
};

/// The whole file, "" if it cannot be read.
inline std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `arg` quoted for /bin/sh (single quotes, embedded ones escaped).
inline std::string ShellQuote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace ukemi::test

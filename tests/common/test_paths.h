#pragma once
// Paths baked in at configure time, and small helpers shared by test folders.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ukemi::test {

inline std::string SourceDir() { return UKEMI_TEST_SOURCE_DIR; }
inline std::string SharedDir() { return UKEMI_TEST_SHARED_DIR; }
inline std::string Hrp4likeUrdf() { return SourceDir() + "/robots/hrp4like/hrp4like.urdf"; }
inline std::string Jvrc1Urdf() { return SharedDir() + "/robots/jvrc1/urdf/jvrc1.urdf"; }

/// Writes `text` to a fresh file under the test temp dir and returns its path. The folder is the
/// process's own: CTest runs test cases as parallel processes, and two of them writing the same
/// file (one truncating it while the other reads) made the reader see an empty document.
inline std::string WriteTempFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "ukemi_tests" /
                   std::to_string(static_cast<long>(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace ukemi::test

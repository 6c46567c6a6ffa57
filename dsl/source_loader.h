#pragma once
// Where scenario files come from: the file system for the tool, an in-memory map for tests and
// the fuzzer (so that a fuzzed `include` never reads a real file).
#include <map>
#include <optional>
#include <string>

namespace ukemi {

class SourceLoader {
 public:
  virtual ~SourceLoader() = default;
  /// Whether `path` names a readable scenario or robot file.
  virtual bool Exists(const std::string& path) const = 0;
  /// The file's text; nullopt with `error` set ("no such file", "not a regular file"...).
  virtual std::optional<std::string> Read(const std::string& path, std::string& error) const = 0;
  /// A key naming the same file for every spelling of its path (for include cycles).
  virtual std::string Identity(const std::string& path) const = 0;
};

/// Regular files only, at most kMaxBytes each (a device or a huge file is an error, not a hang).
class FileSystemLoader : public SourceLoader {
 public:
  static constexpr size_t kMaxBytes = 4 << 20;
  bool Exists(const std::string& path) const override;
  std::optional<std::string> Read(const std::string& path, std::string& error) const override;
  std::string Identity(const std::string& path) const override;
};

/// Files held in memory, by lexically normalised path.
class MemoryLoader : public SourceLoader {
 public:
  void Add(const std::string& path, std::string text);
  bool Exists(const std::string& path) const override;
  std::optional<std::string> Read(const std::string& path, std::string& error) const override;
  std::string Identity(const std::string& path) const override;

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace ukemi

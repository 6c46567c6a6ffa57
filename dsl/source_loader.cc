#include "dsl/source_loader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ukemi {

namespace fs = std::filesystem;

bool FileSystemLoader::Exists(const std::string& path) const {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::optional<std::string> FileSystemLoader::Read(const std::string& path,
                                                  std::string& error) const {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    error = "no such file";
    return std::nullopt;
  }
  if (!fs::is_regular_file(st)) {
    error = "not a regular file";
    return std::nullopt;
  }
  if (fs::file_size(path, ec) > kMaxBytes || ec) {
    error = ec ? ec.message() : "larger than " + std::to_string(kMaxBytes >> 20) + " MB";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot be read";
    return std::nullopt;
  }
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string FileSystemLoader::Identity(const std::string& path) const {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? fs::path(path).lexically_normal().string() : canonical.string();
}

void MemoryLoader::Add(const std::string& path, std::string text) {
  files_[fs::path(path).lexically_normal().string()] = std::move(text);
}

bool MemoryLoader::Exists(const std::string& path) const {
  return files_.count(fs::path(path).lexically_normal().string()) > 0;
}

std::optional<std::string> MemoryLoader::Read(const std::string& path, std::string& error) const {
  const auto it = files_.find(fs::path(path).lexically_normal().string());
  if (it == files_.end()) {
    error = "no such file";
    return std::nullopt;
  }
  return it->second;
}

std::string MemoryLoader::Identity(const std::string& path) const {
  return fs::path(path).lexically_normal().string();
}

}  // namespace ukemi

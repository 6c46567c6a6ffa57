#pragma once
// The texts of every file a scenario reads (the main file, its includes, the `--set` pseudo-file),
// kept so that diagnostics can print the offending line.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/diagnostic.h"

namespace ukemi {

class SourceSet {
 public:
  /// Registers `text` under `name` (the file name diagnostics print). Re-adding replaces it.
  const std::string& Add(const std::string& name, std::string text);
  bool Has(const std::string& name) const { return files_.count(name) > 0; }
  /// The order in which `name` was first added (0 for the first file); -1 if unknown.
  int Order(const std::string& name) const;
  /// Line `line` (1-based) of file `name`, without its newline; "" if unknown.
  std::string Line(const std::string& name, int line) const;
  /// The text `where` underlines (on one line); "" if unknown.
  std::string Text(const SourceLocation& where) const;

 private:
  struct File {
    int order = 0;
    std::string text;
    std::vector<size_t> line_starts;
  };
  std::map<std::string, File> files_;
};

}  // namespace ukemi

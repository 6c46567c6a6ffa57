#pragma once
// A plain-text table with columns padded to their widest cell (UTF-8 aware).
#include <string>
#include <vector>

namespace ukemi {

class TextTable {
 public:
  /// Appends a row; rows may have different lengths (missing cells are blank).
  void AddRow(std::vector<std::string> cells);
  /// The table, each line prefixed by `indent` and ending in '\n'; two spaces between columns.
  std::string Format(const std::string& indent = "") const;

  /// Display width of a UTF-8 string (one column per code point).
  static size_t Width(const std::string& text);

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace ukemi

#pragma once
// User-input diagnostics in the ninja/clang style:
//   scenes/push.fall:12:9: error: expected a duration, got 'fast'
//     push torso force (200, 0, 0) N at fast
//                                         ^~~~
//   hint: durations take a unit: ms, s
// Shared by the scenario language (dsl/) and the robot loader (engine/robot/).
#include <string>
#include <string_view>
#include <vector>

namespace ukemi {

/// A 1-based position in a source file. line == 0 means "the whole file".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  int length = 1;  ///< Characters to underline from `column`.
};

enum class Severity { kError, kWarning, kNote };

/// One message about a user's input, with where it is and, optionally, how to fix it.
struct Diagnostic {
  Severity severity = Severity::kError;
  SourceLocation where;
  std::string message;
  std::string hint;         ///< Empty when there is nothing useful to add.
  std::string source_line;  ///< The offending line's text (without newline); may be empty.
};

/// Renders `d` as `file:line:col: error: message`, then the source line and a caret line
/// (when the line is known), then `hint: ...` (when there is one). Ends with a newline. What
/// comes from the user's files is shown through Printable, the caret under the character it
/// points at as shown (a `\x1b` is four columns wide, a `°` one).
std::string FormatDiagnostic(const Diagnostic& d);

/// `text` safe for a terminal: printable ASCII, tabs, newlines and valid UTF-8 as they are;
/// NUL, ESC and every other control byte, DEL, the C1 controls and bytes that are not UTF-8 as
/// `\xNN` (lowercase hex, one escape per byte): `"a\0b"` -> `a\x00b`.
std::string Printable(std::string_view text);

/// Returns line `line` (1-based) of `text`, without its newline; empty if out of range.
std::string LineOf(const std::string& text, int line);

/// A list of diagnostics gathered while reading one input; errors are counted.
class DiagnosticList {
 public:
  void Add(Diagnostic d);
  void Error(SourceLocation where, std::string message, std::string hint = {},
             std::string source_line = {});
  bool has_errors() const { return errors_ > 0; }
  int error_count() const { return errors_; }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// All diagnostics, formatted, in the order they were added.
  std::string Format() const;

 private:
  std::vector<Diagnostic> items_;
  int errors_ = 0;
};

}  // namespace ukemi

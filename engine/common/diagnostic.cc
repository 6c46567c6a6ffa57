#include "engine/common/diagnostic.h"

#include <algorithm>
#include <sstream>
#include <string_view>

namespace ukemi {

std::string LineOf(const std::string& text, int line) {
  if (line <= 0) return {};
  size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  size_t end = text.find('\n', start);
  std::string out = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return out;
}

namespace {

/// One character of a text as a terminal should show it: its bytes [begin, end), the text
/// shown and the columns that takes.
struct Shown {
  size_t begin = 0, end = 0;
  std::string text;
  int width = 1;
};

/// The length of the valid UTF-8 sequence at `s[i]` (2 to 4), 0 if there is none. Overlong
/// forms, surrogates and code points above U+10FFFF are not valid.
size_t Utf8Length(std::string_view s, size_t i, unsigned* code_point) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i);
  const size_t n = b >= 0xC2 && b <= 0xDF   ? 2
                   : b >= 0xE0 && b <= 0xEF ? 3
                   : b >= 0xF0 && b <= 0xF4 ? 4
                                            : 0;
  if (n == 0) return 0;
  unsigned cp = b & (0x7Fu >> n);  // The lead byte's payload: 5, 4 or 3 bits.
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF ||
      (cp >= 0xD800 && cp <= 0xDFFF))
    return 0;
  *code_point = cp;
  return n;
}

std::string HexEscape(std::string_view bytes) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    out += "\\x";
    out += kHex[b >> 4];
    out += kHex[b & 0xF];
  }
  return out;
}

/// `text` split into what a terminal shows: printable ASCII and valid UTF-8 as they are (one
/// column each), tabs kept (and newlines with `keep_newlines`), every other byte — NUL, ESC and the
/// other control characters, DEL, the C1 controls U+0080..U+009F and bytes that are not UTF-8 —
/// as `\xNN` (four columns), so that a byte in a user's file can neither cut the output nor
/// drive the terminal.
std::vector<Shown> Split(std::string_view text, bool keep_newlines) {
  std::vector<Shown> out;
  for (size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    Shown s;
    s.begin = i;
    unsigned cp = 0;
    size_t n = 1;
    if (b == '\t' || (b == '\n' && keep_newlines) || (b >= 0x20 && b < 0x7F)) {
      s.text = std::string(1, static_cast<char>(b));
    } else if (b >= 0x80 && (n = Utf8Length(text, i, &cp)) > 0 && cp >= 0xA0) {
      s.text = std::string(text.substr(i, n));
    } else {
      n = b >= 0x80 && n > 0 ? n : 1;  // A C1 control: both its bytes; otherwise one.
      s.text = HexEscape(text.substr(i, n));
      s.width = static_cast<int>(s.text.size());
    }
    i += n;
    s.end = i;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::string Printable(std::string_view text) {
  std::string out;
  for (const Shown& s : Split(text, true)) out += s.text;
  return out;
}

std::string FormatDiagnostic(const Diagnostic& d) {
  std::ostringstream os;
  os << Printable(d.where.file);
  if (d.where.line > 0) {
    os << ':' << d.where.line;
    if (d.where.column > 0) os << ':' << d.where.column;
  }
  switch (d.severity) {
    case Severity::kError: os << ": error: "; break;
    case Severity::kWarning: os << ": warning: "; break;
    case Severity::kNote: os << ": note: "; break;
  }
  os << Printable(d.message) << '\n';
  if (d.where.line > 0 && !d.source_line.empty()) {
    // The column and length count bytes; the caret goes under the characters as shown.
    const std::vector<Shown> line = Split(d.source_line, false);
    std::string shown;
    for (const Shown& s : line) shown += s.text;
    os << "  " << shown << '\n';
    if (d.where.column > 0) {
      const size_t first = static_cast<size_t>(d.where.column - 1);
      const size_t last = first + static_cast<size_t>(std::max(1, d.where.length));
      std::string caret = "  ";
      int underline = 0;
      size_t covered = 0;  // Bytes of the line before `last` that the characters account for.
      for (const Shown& s : line) {
        if (s.end <= first)  // Keep tabs so that the caret lines up under tab-indented text.
          caret +=
              s.text == "\t" ? std::string("\t") : std::string(static_cast<size_t>(s.width), ' ');
        else if (s.begin < last)
          underline += s.width;
        covered = std::min(s.end, last);
      }
      // Past the end of the line (a token that runs on, "expected ... at the end"): one
      // column per byte, the caret just after the line at the least.
      if (last > std::max(covered, first))
        underline += static_cast<int>(last - std::max(covered, first));
      caret += '^';
      caret += std::string(static_cast<size_t>(std::max(0, underline - 1)), '~');
      os << caret << '\n';
    }
  }
  if (!d.hint.empty()) os << "  hint: " << Printable(d.hint) << '\n';
  return os.str();
}

void DiagnosticList::Add(Diagnostic d) {
  if (d.severity == Severity::kError) ++errors_;
  items_.push_back(std::move(d));
}

void DiagnosticList::Error(SourceLocation where, std::string message, std::string hint,
                           std::string source_line) {
  Diagnostic d;
  d.where = std::move(where);
  d.message = std::move(message);
  d.hint = std::move(hint);
  d.source_line = std::move(source_line);
  Add(std::move(d));
}

std::string DiagnosticList::Format() const {
  std::string out;
  for (const auto& d : items_) out += FormatDiagnostic(d);
  return out;
}

}  // namespace ukemi

#include "controller/qp/qp_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

namespace ukemi::qp {
namespace {

constexpr const char* kMagic = "ukemi-qp 1";
constexpr long kMaxEntries = 4'000'000;  // Per matrix (32 MB): guards against absurd headers.

void AppendNumber(std::string* out, double v) {
  if (std::isnan(v)) {
    *out += "nan";
  } else if (std::isinf(v)) {
    *out += v > 0 ? "inf" : "-inf";
  } else {
    char buffer[32];
    const auto [end, ec] =
        std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
    out->append(buffer, ec == std::errc() ? end : buffer);
  }
}

void AppendRow(std::string* out, const double* v, Eigen::Index size, Eigen::Index stride) {
  for (Eigen::Index j = 0; j < size; ++j) {
    if (j) *out += ' ';
    AppendNumber(out, v[j * stride]);
  }
  *out += '\n';
}

void AppendMatrix(std::string* out, const char* name, const Eigen::MatrixXd& m) {
  *out += name;
  *out += ' ' + std::to_string(m.rows()) + ' ' + std::to_string(m.cols()) + '\n';
  for (Eigen::Index i = 0; i < m.rows(); ++i) AppendRow(out, m.data() + i, m.cols(), m.rows());
}

void AppendVector(std::string* out, const char* name, const Eigen::VectorXd& v) {
  *out += name;
  *out += ' ' + std::to_string(v.size()) + '\n';
  if (v.size()) AppendRow(out, v.data(), v.size(), 1);
}

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  bool Fail(const std::string& message) {
    error_ = "line " + std::to_string(line_number_) + ": " + message;
    return false;
  }
  const std::string& error() const { return error_; }

  // The next line (without '\n'); false at the end of the text.
  bool NextLine(std::string_view* line) {
    if (pos_ >= text_.size()) {
      ++line_number_;
      return false;
    }
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string::npos ? text_.size() : end;
    *line = std::string_view(text_).substr(pos_, stop - pos_);
    pos_ = end == std::string::npos ? text_.size() : end + 1;
    ++line_number_;
    return true;
  }

  static std::vector<std::string_view> Split(std::string_view line) {
    std::vector<std::string_view> fields;
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      if (j > i) fields.push_back(line.substr(i, j - i));
      i = j;
    }
    return fields;
  }

  static bool ParseNumber(std::string_view field, double* v) {
    if (field == "inf" || field == "+inf") {
      *v = std::numeric_limits<double>::infinity();
      return true;
    }
    if (field == "-inf") {
      *v = -std::numeric_limits<double>::infinity();
      return true;
    }
    if (field == "nan" || field == "-nan") {
      *v = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), *v);
    return ec == std::errc() && end == field.data() + field.size();
  }

  static bool ParseCount(std::string_view field, long* v) {
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), *v);
    return ec == std::errc() && end == field.data() + field.size() && *v >= 0 && *v <= kMaxEntries;
  }

  bool ReadNumbers(long count, double* out, const char* what) {
    std::string_view line;
    if (!NextLine(&line)) return Fail(std::string("unexpected end of file in ") + what);
    const auto fields = Split(line);
    if (static_cast<long>(fields.size()) != count) {
      return Fail(std::string(what) + ": expected " + std::to_string(count) + " numbers, found " +
                  std::to_string(fields.size()));
    }
    for (long j = 0; j < count; ++j) {
      if (!ParseNumber(fields[j], &out[j])) {
        return Fail(std::string(what) + ": not a number: '" + std::string(fields[j]) + "'");
      }
    }
    return true;
  }

  bool ReadMatrix(const char* name, Eigen::MatrixXd* m) {
    std::string_view line;
    if (!NextLine(&line)) return Fail(std::string("unexpected end of file, expected ") + name);
    const auto fields = Split(line);
    long rows = 0, cols = 0;
    if (fields.size() != 3 || fields[0] != name || !ParseCount(fields[1], &rows) ||
        !ParseCount(fields[2], &cols) || rows * cols > kMaxEntries) {
      return Fail(std::string("expected '") + name + " ROWS COLS'");
    }
    m->resize(rows, cols);
    std::vector<double> row(cols);
    for (long i = 0; i < rows; ++i) {
      if (!ReadNumbers(cols, row.data(), name)) return false;
      for (long j = 0; j < cols; ++j) (*m)(i, j) = row[j];
    }
    return true;
  }

  bool ReadVector(const char* name, Eigen::VectorXd* v) {
    std::string_view line;
    if (!NextLine(&line)) return Fail(std::string("unexpected end of file, expected ") + name);
    const auto fields = Split(line);
    long size = 0;
    if (fields.size() != 2 || fields[0] != name || !ParseCount(fields[1], &size)) {
      return Fail(std::string("expected '") + name + " SIZE'");
    }
    v->resize(size);
    return size == 0 || ReadNumbers(size, v->data(), name);
  }

  bool Parse(QpProblem* p) {
    std::string_view line;
    if (!NextLine(&line) || line != kMagic) {
      return Fail(std::string("not a QP dump (expected '") + kMagic + "')");
    }
    if (!NextLine(&line)) return Fail("unexpected end of file, expected 'n N'");
    const auto fields = Split(line);
    long n = 0;
    if (fields.size() != 2 || fields[0] != "n" || !ParseCount(fields[1], &n)) {
      return Fail("expected 'n N'");
    }
    if (!ReadMatrix("H", &p->H) || !ReadVector("g", &p->g) || !ReadMatrix("A_eq", &p->A_eq) ||
        !ReadVector("b_eq", &p->b_eq) || !ReadMatrix("C", &p->C) ||
        !ReadVector("c_lower", &p->c_lower) || !ReadVector("c_upper", &p->c_upper) ||
        !ReadVector("x_lower", &p->x_lower) || !ReadVector("x_upper", &p->x_upper)) {
      return false;
    }
    if (p->H.rows() != n)
      return Fail("H has " + std::to_string(p->H.rows()) + " rows, n is " + std::to_string(n));
    if (!NextLine(&line) || line != "end") return Fail("expected 'end'");
    while (NextLine(&line)) {
      if (!Split(line).empty()) return Fail("text after 'end'");
    }
    return true;
  }

 private:
  const std::string& text_;
  size_t pos_ = 0;
  int line_number_ = 0;
  std::string error_;
};

}  // namespace

std::string FormatQpProblem(const QpProblem& p) {
  std::string out = std::string(kMagic) + '\n';
  out += "n " + std::to_string(p.H.rows()) + '\n';
  AppendMatrix(&out, "H", p.H);
  AppendVector(&out, "g", p.g);
  AppendMatrix(&out, "A_eq", p.A_eq);
  AppendVector(&out, "b_eq", p.b_eq);
  AppendMatrix(&out, "C", p.C);
  AppendVector(&out, "c_lower", p.c_lower);
  AppendVector(&out, "c_upper", p.c_upper);
  AppendVector(&out, "x_lower", p.x_lower);
  AppendVector(&out, "x_upper", p.x_upper);
  out += "end\n";
  return out;
}

std::optional<QpProblem> ParseQpProblem(const std::string& text, std::string* error) {
  QpProblem p;
  Parser parser(text);
  if (!parser.Parse(&p)) {
    if (error) *error = parser.error();
    return std::nullopt;
  }
  return p;
}

bool WriteQpProblem(const QpProblem& problem, const std::string& path, std::string* error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    if (error) *error = path + ": cannot open for writing";
    return false;
  }
  out << FormatQpProblem(problem);
  out.close();
  if (!out) {
    if (error) *error = path + ": write failed";
    return false;
  }
  return true;
}

std::optional<QpProblem> ReadQpProblem(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = path + ": cannot open";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    if (error) *error = path + ": read failed";
    return std::nullopt;
  }
  std::string parse_error;
  auto p = ParseQpProblem(text.str(), &parse_error);
  if (!p && error) *error = path + ":" + parse_error.substr(5);  // "path:LINE: message".
  return p;
}

bool DumpQpProblem(const QpProblem& p, const std::string& dir, const std::string& prefix, double t,
                   std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  char name[32];
  std::snprintf(name, sizeof name, "_%07.3f.qp", t);
  return WriteQpProblem(p, dir + "/" + prefix + name, error);
}

}  // namespace ukemi::qp

#pragma once
// Text dump of a QpProblem, for replaying the controller's problems in tests and benchmarks.
//
//   ukemi-qp 1                     magic and version
//   n 3                            number of variables
//   H 3 3                          a matrix: name, rows, cols, then one line per row
//   2 0 0
//   ...
//   g 3                            a vector: name, size, then one line (none if the size is 0)
//   1 2 3
//   A_eq 1 3 / b_eq 1 / C 2 3 / c_lower 2 / c_upper 2 / x_lower 3 / x_upper 3   (this order)
//   end
//
// Numbers are written with 17 significant digits (%.17g, so they read back bit for bit),
// infinities as inf / -inf; NaN is written as nan and read back (a dumped NaN problem replays).
// Fields are separated by single spaces, lines by '\n'; the output of a problem is unique.
#include <optional>
#include <string>

#include "controller/qp/qp.h"

namespace ukemi::qp {

/// Writes `problem` to `path`; false with *error (if given) on an I/O failure.
bool WriteQpProblem(const QpProblem& problem, const std::string& path, std::string* error);

/// Writes `p` to `dir`/`prefix`_TTT.ttt.qp (t in seconds, %07.3f), creating `dir`: the
/// controllers' fixture dumps (UKEMI_QP_DUMP_DIR). False (and `error`) if it cannot.
bool DumpQpProblem(const QpProblem& p, const std::string& dir, const std::string& prefix, double t,
                   std::string* error = nullptr);

/// The problem of a file written by WriteQpProblem; nullopt with *error (if given) "path:line:
/// message" on a malformed file. Sizes are checked against the file's own headers, not for a
/// well-posed problem (a dumped invalid problem reads back as such).
std::optional<QpProblem> ReadQpProblem(const std::string& path, std::string* error);

/// The same on strings (what the file functions use).
std::string FormatQpProblem(const QpProblem& problem);
std::optional<QpProblem> ParseQpProblem(const std::string& text, std::string* error);

}  // namespace ukemi::qp

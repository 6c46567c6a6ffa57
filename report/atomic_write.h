#pragma once
// Output files appear completely or not at all: written to `NAME.tmp.<pid>` beside the target,
// flushed, then renamed over it (rename(2) is atomic within a file system).
#include <functional>
#include <ostream>
#include <string>

namespace ukemi {

/// Writes `content` to `path` atomically, creating missing parent folders. Throws
/// std::runtime_error naming the path and the system error; no temporary file is left behind.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// The same with the content produced by `write` into a stream. If `write` throws, the
/// temporary file is removed, `path` is left as it was, and the exception propagates.
void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write);

/// The temporary name used for `path` by this process: `path.tmp.<pid>`.
std::string TemporaryPathFor(const std::string& path);

}  // namespace ukemi

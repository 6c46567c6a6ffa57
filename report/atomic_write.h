#pragma once
// Output files and folders appear completely or not at all (docs/outputs.md "Files"):
// - a file is written to `NAME.tmp.<pid>` beside the target, then renamed over it;
// - a run's folder is written whole under `DIR.tmp.<pid>` beside it, then moved into place, an
//   existing DIR being replaced as a whole (StagedFolder);
// - `PATH.lock` (PathLock) keeps a second process from writing the same place at the same time.
// rename(2) is atomic within a file system. Errors carry the system's reason (strerror).
#include <functional>
#include <memory>
#include <ostream>
#include <string>

namespace ukemi {

/// Writes `content` to `path` atomically, creating missing parent folders. Throws
/// std::runtime_error naming the path and the system error ("cannot write 'x/summary.json': No
/// space left on device"); no temporary file is left behind. Stale temporaries of `path` left
/// by dead processes (RemoveStaleTemporaries) are removed first.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// The same with the content produced by `write` into a stream. If `write` throws, the
/// temporary file is removed, `path` is left as it was, and the exception propagates.
void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write);

/// The temporary name used for `path` by this process: `path.tmp.<pid>`.
std::string TemporaryPathFor(const std::string& path);

/// Whether `name` is the name of a temporary (`BASE.tmp.<pid>` or `BASE.tmp.<pid>.<more>`);
/// sets `pid` to its process id.
bool IsTemporaryName(const std::string& name, long& pid);

/// Whether process `pid` is alive on this machine (kill(pid, 0)).
bool ProcessIsAlive(long pid);

/// Removes the temporaries `path.tmp.<pid>[.<more>]` (files or folders) beside `path` whose
/// process is not alive. Never throws; what cannot be removed stays.
void RemoveStaleTemporaries(const std::string& path);

/// A folder written under a temporary name beside its target and moved into place whole.
class StagedFolder {
 public:
  /// Creates the parent folders of `target` and the empty folder `target.tmp.<pid>` (another
  /// suffix when this process already stages `target` in another thread); with `remove_stale`,
  /// removes stale temporaries of `target` first (RemoveStaleTemporaries). Throws
  /// std::runtime_error with the path and the reason.
  explicit StagedFolder(std::string target, bool remove_stale = true);
  /// Removes the staging folder if it was not committed.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::string& path() const { return staging_; }  ///< Where to write the files.
  const std::string& target() const { return target_; }

  /// Moves the folder to `target`. An existing `target` is replaced as a whole: exchanged
  /// atomically with the staging folder (renameat2 RENAME_EXCHANGE) where the file system can,
  /// else moved aside first; then removed. Throws std::runtime_error; the staging folder is
  /// then removed by the destructor and `target` is as it was.
  void Commit();

  /// `text` with the staging path replaced by the target's (messages name the final files).
  std::string Shown(const std::string& text) const;

 private:
  std::string target_, staging_;
  bool committed_ = false;
};

/// An exclusive lock on `PATH.lock` (flock; created, and removed when released), held while
/// this process writes PATH. The kernel releases it when the process dies, however it dies.
class PathLock {
 public:
  /// Takes the lock without waiting. nullptr and `error` when another process holds it ("PATH
  /// is being written by another process (pid N, lock PATH.lock)") or the lock file cannot be
  /// created (the path and the system's reason: the place is not writable). The parent folder
  /// of PATH must exist. A lock this process holds already is shared, not refused.
  static std::shared_ptr<PathLock> TryLock(const std::string& path, std::string& error);
  ~PathLock();
  PathLock(const PathLock&) = delete;
  PathLock& operator=(const PathLock&) = delete;

  const std::string& lock_path() const { return lock_path_; }

 private:
  PathLock(std::string lock_path, int fd) : lock_path_(std::move(lock_path)), fd_(fd) {}
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace ukemi

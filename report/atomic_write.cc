#include "report/atomic_write.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <streambuf>
#include <vector>

namespace ukemi {
namespace fs = std::filesystem;

namespace {

std::string Reason(int error) { return std::strerror(error); }

std::runtime_error CannotWrite(const std::string& path, int error) {
  return std::runtime_error("cannot write '" + path + "': " + Reason(error));
}

/// A stream buffer that writes to a file descriptor with write(2) and remembers the first
/// error (errno), so that the message can say why ("No space left on device").
class FdStreamBuf : public std::streambuf {
 public:
  explicit FdStreamBuf(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!Drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return Drain() ? 0 : -1; }

 private:
  bool Drain() {
    if (error_ != 0) return false;
    const char* p = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += n;
      left -= static_cast<size_t>(n);
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }

  int fd_;
  int error_ = 0;
  std::vector<char> buffer_;
};

/// `path` without trailing separators ("out/" → "out"), so that it has a file name.
fs::path WithFileName(const std::string& path) {
  fs::path p(path);
  while (!p.has_filename() && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  return p;
}

void CreateParentOf(const fs::path& target) {
  if (!target.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create folder '" + target.parent_path().string() +
                             "': " + ec.message());
}

}  // namespace

std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(static_cast<long long>(::getpid()));
}

bool IsTemporaryName(const std::string& name, long& pid) {
  // The first ".tmp." followed by digits, then the end or '.' (BASE.tmp.<pid>.old).
  for (size_t start = name.find(".tmp."); start != std::string::npos;
       start = name.find(".tmp.", start + 1)) {
    size_t i = start + 5, end = i;
    while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
    if (end == i || end - i > 9 || (end < name.size() && name[end] != '.')) continue;
    pid = std::stol(name.substr(i, end - i));
    return start > 0;
  }
  return false;
}

bool ProcessIsAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

void RemoveStaleTemporaries(const std::string& path) {
  const fs::path target = WithFileName(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long pid = 0;
    if (name.compare(0, prefix.size(), prefix) != 0 || !IsTemporaryName(name, pid)) continue;
    if (pid == static_cast<long>(::getpid()) || ProcessIsAlive(pid)) continue;
    stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  CreateParentOf(target);
  RemoveStaleTemporaries(path);
  const std::string tmp = TemporaryPathFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CannotWrite(path, errno);
  bool open = true;
  try {
    {
      FdStreamBuf buffer(fd);
      std::ostream out(&buffer);
      write(out);
      out.flush();
      if (buffer.error() != 0) throw CannotWrite(path, buffer.error());
      if (!out) throw std::runtime_error("cannot write '" + path + "': the stream failed");
    }
    open = false;
    if (::close(fd) != 0) throw CannotWrite(path, errno);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
      const int e = errno;
      throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + Reason(e));
    }
  } catch (...) {
    if (open) ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  WriteFileAtomically(path, [&content](std::ostream& out) { out << content; });
}

// ---------------------------------------------------------------------------------------------
// StagedFolder

namespace {

std::mutex& StagingMutex() {
  static std::mutex m;
  return m;
}
/// Staging folders of this process in use (one target may be staged by two threads).
std::set<std::string>& StagingInUse() {
  static std::set<std::string> in_use;
  return in_use;
}

}  // namespace

StagedFolder::StagedFolder(std::string target, bool remove_stale)
    : target_(WithFileName(target).string()) {
  const fs::path t(target_);
  const std::string name = t.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw std::runtime_error("cannot replace '" + target_ + "' as a whole: name a folder");
  CreateParentOf(t);
  if (remove_stale) RemoveStaleTemporaries(target_);
  const std::string base = TemporaryPathFor(target_);
  for (int n = 1;; ++n) {
    const std::string candidate = n == 1 ? base : base + "." + std::to_string(n);
    {
      std::lock_guard<std::mutex> lock(StagingMutex());
      if (!StagingInUse().insert(candidate).second) continue;
    }
    // Not in use by this process: a leftover of an earlier process that had the same pid.
    std::error_code ec;
    fs::remove_all(candidate, ec);
    if (::mkdir(candidate.c_str(), 0755) != 0) {
      const int e = errno;
      std::lock_guard<std::mutex> lock(StagingMutex());
      StagingInUse().erase(candidate);
      throw std::runtime_error("cannot create folder '" + candidate + "': " + Reason(e));
    }
    staging_ = candidate;
    return;
  }
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  fs::remove_all(staging_, ec);  // Uncommitted files, or the replaced folder after a commit.
  std::lock_guard<std::mutex> lock(StagingMutex());
  StagingInUse().erase(staging_);
}

void StagedFolder::Commit() {
  if (committed_) return;
  struct stat st {};
  if (::lstat(target_.c_str(), &st) != 0) {
    if (errno != ENOENT) throw std::runtime_error("cannot use '" + target_ + "': " + Reason(errno));
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int e = errno;
      throw std::runtime_error("cannot move '" + staging_ + "' to '" + target_ + "': " + Reason(e));
    }
    committed_ = true;
    return;
  }
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error("'" + target_ + "' exists and is not a folder");
  // Exchange: `target` is the old folder or the new one, never absent or mixed.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;  // The staging name now holds the old folder; the destructor removes it.
    std::error_code ec;
    fs::remove_all(staging_, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
    const int e = errno;
    throw std::runtime_error("cannot move '" + staging_ + "' to '" + target_ + "': " + Reason(e));
  }
  // A file system without RENAME_EXCHANGE (NFS): the old folder is moved aside first, so that
  // for a moment `target` is absent (never mixed).
  const std::string aside = staging_ + ".old";
  if (::rename(target_.c_str(), aside.c_str()) != 0) {
    const int e = errno;
    throw std::runtime_error("cannot move '" + target_ + "' aside: " + Reason(e));
  }
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    const int e = errno;
    ::rename(aside.c_str(), target_.c_str());
    throw std::runtime_error("cannot move '" + staging_ + "' to '" + target_ + "': " + Reason(e));
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(aside, ec);
}

std::string StagedFolder::Shown(const std::string& text) const {
  if (staging_.empty()) return text;
  std::string out = text;
  for (size_t at = out.find(staging_); at != std::string::npos;
       at = out.find(staging_, at + target_.size()))
    out.replace(at, staging_.size(), target_);
  return out;
}

// ---------------------------------------------------------------------------------------------
// PathLock

std::shared_ptr<PathLock> PathLock::TryLock(const std::string& path, std::string& error) {
  const std::string lock = WithFileName(path).string() + ".lock";
  std::error_code ec;
  const fs::path absolute = fs::absolute(lock, ec);
  // Held by this process already (another thread, or an earlier claim still alive): shared. The
  // pid is part of the key: a forked child does not hold its parent's locks.
  const std::string key = std::to_string(static_cast<long long>(::getpid())) + ":" +
                          (ec ? fs::path(lock) : absolute).lexically_normal().string();
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<PathLock>> held_locks;
  std::lock_guard<std::mutex> guard(mutex);
  if (const auto it = held_locks.find(key); it != held_locks.end())
    if (std::shared_ptr<PathLock> existing = it->second.lock()) return existing;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      error = "cannot create the lock '" + lock + "': " + Reason(errno);
      return nullptr;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == EWOULDBLOCK) {
        char text[32] = {};
        const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
        std::string pid = n > 0 ? std::string(text, static_cast<size_t>(n)) : "";
        while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
        error = "'" + WithFileName(path).string() + "' is being written by another process (" +
                (pid.empty() ? std::string("") : "pid " + pid + ", ") + "lock '" + lock + "')";
      } else {
        error = "cannot lock '" + lock + "': " + Reason(e);
      }
      ::close(fd);
      return nullptr;
    }
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) == 0 && ::stat(lock.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
        held.st_ino == now.st_ino) {
      // Who holds it, for the message of a second writer (best effort: a full disk may refuse).
      const std::string pid = std::to_string(static_cast<long long>(::getpid())) + "\n";
      if (::ftruncate(fd, 0) == 0) {
        const ssize_t written = ::pwrite(fd, pid.data(), pid.size(), 0);
        (void)written;
      }
      std::shared_ptr<PathLock> held_lock(new PathLock(lock, fd));
      held_locks[key] = held_lock;
      return held_lock;
    }
    ::close(fd);  // Its holder removed it as we opened it: take the new one.
  }
  error = "cannot lock '" + lock + "': it keeps being replaced";
  return nullptr;
}

PathLock::~PathLock() {
  // Removed while still held: a process that opened it meanwhile sees another inode and retries.
  ::unlink(lock_path_.c_str());
  ::close(fd_);
}

}  // namespace ukemi

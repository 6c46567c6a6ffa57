#include "engine/render/ffmpeg_pipe.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace ukemi {
namespace {

using Clock = std::chrono::steady_clock;

bool IsExecutable(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}

std::string FormatFps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

std::string FfmpegMissingMessage(const std::string& where) {
  return "cannot encode: " + where + " (install it: apt-get install ffmpeg, or set " +
         FfmpegPipe::kFfmpegEnv + " to its path)";
}

}  // namespace

std::string FfmpegPipe::FindFfmpeg() {
  if (const char* env = std::getenv(kFfmpegEnv); env != nullptr && env[0] != '\0') {
    return IsExecutable(env) ? std::string(env) : std::string();
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
    if (IsExecutable(candidate)) return candidate;
  }
  return {};
}

RenderStatus FfmpegPipe::CheckAvailable() {
  if (!FindFfmpeg().empty()) return {};
  const char* env = std::getenv(kFfmpegEnv);
  return RenderStatus::Failure(
      RenderError::kNoFfmpeg,
      FfmpegMissingMessage(env != nullptr && env[0] != '\0'
                               ? std::string(kFfmpegEnv) + "='" + env + "' is not executable"
                               : "the ffmpeg executable was not found on PATH"));
}

RenderStatus FfmpegPipe::Start(Format format, int width, int height, double fps,
                               const std::string& path, std::unique_ptr<FfmpegPipe>* out) {
  if (RenderStatus available = CheckAvailable(); !available.ok()) return available;
  const std::string ffmpeg = FindFfmpeg();
  std::unique_ptr<FfmpegPipe> p(new FfmpegPipe());
  p->path_ = path;
  p->temp_path_ = path + ".tmp" + std::to_string(getpid());
  char log_template[] = "/tmp/ukemi-ffmpeg-XXXXXX";
  const int log_fd = mkostemp(log_template, O_CLOEXEC);
  if (log_fd < 0) {
    return RenderStatus::Failure(
        RenderError::kEncodeFailed,
        std::string("cannot create ffmpeg's log file: ") + std::strerror(errno));
  }
  p->log_path_ = log_template;

  std::vector<std::string> args = {
      ffmpeg,     "-hide_banner", "-nostats", "-loglevel",
      "error",    "-y",           "-f",       "rawvideo",
      "-pix_fmt", "rgb24",        "-s",       std::to_string(width) + "x" + std::to_string(height),
      "-r",       FormatFps(fps), "-i",       "pipe:0",
      "-an"};
  if (format == Format::kMp4) {
    // superfast: about 17 ms of CPU per 1280x720 frame, ~0.4 MB per second of video.
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "superfast", "-crf", "21", "-pix_fmt",
                             "yuv420p", "-threads", "2", "-map_metadata", "-1", "-fflags",
                             "+bitexact", "-movflags", "+faststart", "-f", "mp4"});
  } else {
    args.insert(args.end(), {"-frames:v", "1", "-c:v", "png", "-f", "image2pipe"});
  }
  args.push_back(p->temp_path_);

  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    close(log_fd);
    return RenderStatus::Failure(RenderError::kEncodeFailed,
                                 std::string("socketpair: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sv[1]);
  close(log_fd);
  if (rc != 0) {
    close(sv[0]);
    return RenderStatus::Failure(
        RenderError::kNoFfmpeg,
        FfmpegMissingMessage("cannot start '" + ffmpeg + "': " + std::strerror(rc)));
  }
  p->fd_ = sv[0];
  p->pid_ = pid;
  *out = std::move(p);
  return {};
}

bool FfmpegPipe::Write(const Image& frame) {
  if (write_failed_) return false;
  const auto t0 = Clock::now();
  const std::uint8_t* data = frame.pixels().data();
  size_t left = frame.pixels().size();
  while (left > 0) {
    const ssize_t n = send(fd_, data, left, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      write_failed_ = true;
      break;
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  wait_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  return !write_failed_;
}

std::string FfmpegPipe::ReadLog() const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

RenderStatus FfmpegPipe::Finish() {
  const auto t0 = Clock::now();
  close(fd_);
  fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  wait_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string log = ReadLog();
  std::remove(log_path_.c_str());
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && !write_failed_;
  if (!ok) {
    std::remove(temp_path_.c_str());
    std::string why = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                        : "killed by signal " + std::to_string(WTERMSIG(status));
    return RenderStatus::Failure(
        RenderError::kEncodeFailed,
        "ffmpeg failed writing '" + path_ + "' (" + why + (log.empty() ? ")" : "): " + log));
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(temp_path_.c_str());
    return RenderStatus::Failure(RenderError::kEncodeFailed,
                                 "cannot move the encoded file to '" + path_ + "': " + err);
  }
  return {};
}

void FfmpegPipe::Abort() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (!temp_path_.empty()) std::remove(temp_path_.c_str());
  if (!log_path_.empty()) std::remove(log_path_.c_str());
}

FfmpegPipe::~FfmpegPipe() {
  if (pid_ > 0 || fd_ >= 0) Abort();
}

}  // namespace ukemi

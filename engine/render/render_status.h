#pragma once
// The outcome of a render call (a failed render is data, STYLE.md §7): the caller prints the
// message and the run still completes.
#include <string>
#include <utility>

namespace ukemi {

/// Why a video or snapshot could not be made; kOk when it was written.
enum class RenderError {
  kOk,
  kNoEglDevice,   ///< No EGL display / GL 3.3 context could be opened (see docs/video.md).
  kGlFailure,     ///< The context opened but a GL call, shader or framebuffer failed.
  kNoFfmpeg,      ///< The `ffmpeg` executable was not found.
  kEncodeFailed,  ///< ffmpeg exited with an error, or the output could not be renamed.
  kBadInput,      ///< Empty recording, bad resolution or frame rate, unreadable mesh.
};

/// What RenderVideo / RenderSnapshot / RenderComparisonVideo did.
struct RenderStatus {
  RenderError error = RenderError::kOk;
  std::string message;      ///< Empty when ok; otherwise what failed and how to fix it.
  int frames = 0;           ///< Frames encoded.
  double render_s = 0;      ///< Wall time spent drawing and reading back frames [s].
  double encode_s = 0;      ///< Wall time spent waiting on ffmpeg (pipe writes, final flush) [s].
  std::string gl_renderer;  ///< GL_RENDERER of the context used (e.g. "llvmpipe (LLVM 15...)").

  bool ok() const { return error == RenderError::kOk; }
  /// A failed status with this error and message.
  static RenderStatus Failure(RenderError error, std::string message) {
    RenderStatus s;
    s.error = error;
    s.message = std::move(message);
    return s;
  }
};

}  // namespace ukemi

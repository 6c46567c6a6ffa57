#pragma once
// An offscreen OpenGL 3.3 core context through EGL (no X server, no window): Mesa's surfaceless
// platform first, then EGL_EXT_platform_device, then the default display. It owns a framebuffer
// object (RGBA8, 24-bit depth, 8-bit stencil) that every draw goes to. No multisampling: on
// llvmpipe the resolve alone costs more than drawing a frame.
#include <memory>
#include <string>

#include "engine/render/render_status.h"
#include "image/image.h"

namespace ukemi {

class EglContext {
 public:
  /// Environment variable that, when set to a non-empty value other than "0", makes Open() fail
  /// as if no EGL device existed (tests, and machines where rendering must be skipped).
  static constexpr const char* kDisableEnv = "UKEMI_RENDER_DISABLE_EGL";

  /// Opens a context and makes it current on this thread, with a width × height framebuffer.
  /// On failure returns kNoEglDevice / kGlFailure and a message that says what was tried and
  /// which packages fix it.
  static RenderStatus Open(int width, int height, std::unique_ptr<EglContext>* out);

  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Binds the framebuffer for drawing, with the viewport set to all of it.
  void BindFramebuffer();
  /// Clears the whole framebuffer (colour to this colour, depth, stencil).
  void Clear(float r, float g, float b);
  /// Reads the frame back into `image` (top row first).
  void ReadRgb(Image* image);
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Handles;
  EglContext();
  std::unique_ptr<Handles> h_;
  std::string renderer_;
  int width_ = 0, height_ = 0;
};

/// The message RenderStatus carries when no EGL device could be opened; `details` lists the
/// attempts. Exposed so that tests and docs quote the same text.
std::string NoEglDeviceMessage(const std::string& details);

}  // namespace ukemi

#include "engine/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "engine/render/gl_internal.h"

namespace ukemi {
namespace {

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string EglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

// Contexts alive per display: EGL displays are per process, not per context, so a display is
// terminated only when the last context on it goes (renders on several threads stay safe).
std::mutex& DisplayMutex() {
  static std::mutex m;
  return m;
}
std::map<EGLDisplay, int>& DisplayUsers() {
  static std::map<EGLDisplay, int> users;
  return users;
}

bool Disabled() {
  const char* v = std::getenv(EglContext::kDisableEnv);
  return v != nullptr && v[0] != '\0' && std::strcmp(v, "0") != 0;
}

// Initializes `dpy`; on failure appends the reason to `tried`.
bool TryInitialize(EGLDisplay dpy, const std::string& what, std::string* tried) {
  if (dpy == EGL_NO_DISPLAY) {
    *tried += what + ": no display (" + EglErrorName(eglGetError()) + "); ";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (eglInitialize(dpy, &major, &minor) != EGL_TRUE) {
    *tried += what + ": eglInitialize failed (" + EglErrorName(eglGetError()) + "); ";
    return false;
  }
  return true;
}

EGLDisplay OpenDisplay(std::string* tried) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr) {
    *tried += "EGL client extensions unavailable (" + EglErrorName(eglGetError()) +
              ", is an EGL vendor library such as libEGL_mesa installed?); ";
  }
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display != nullptr && HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay dpy =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (TryInitialize(dpy, "surfaceless", tried)) return dpy;
  } else {
    *tried += "surfaceless: EGL_MESA_platform_surfaceless not offered; ";
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (get_platform_display != nullptr && query_devices != nullptr &&
      HasExtension(client, "EGL_EXT_platform_device")) {
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (query_devices(16, devices, &n) == EGL_TRUE) {
      for (EGLint i = 0; i < n; ++i) {
        EGLDisplay dpy = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (TryInitialize(dpy, "device " + std::to_string(i), tried)) return dpy;
      }
      if (n == 0) *tried += "device: no EGL devices; ";
    } else {
      *tried += "device: eglQueryDevicesEXT failed; ";
    }
  } else {
    *tried += "device: EGL_EXT_platform_device not offered; ";
  }
  EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (TryInitialize(dpy, "default display", tried)) return dpy;
  return EGL_NO_DISPLAY;
}

}  // namespace

std::string NoEglDeviceMessage(const std::string& details) {
  return "no EGL device could be opened for offscreen OpenGL 3.3 rendering (" + details +
         "); install Mesa's EGL and software rasterizer (Debian/Ubuntu: apt-get install "
         "libegl1-mesa libgl1-mesa-dri), and if a stale DISPLAY or WAYLAND_DISPLAY gets in the "
         "way, run with EGL_PLATFORM=surfaceless";
}

struct EglContext::Handles {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint fbo = 0, color = 0, depth = 0;
  std::vector<std::uint8_t> rows;  // Bottom-up read-back buffer.
};

EglContext::EglContext() : h_(std::make_unique<Handles>()) {}

EglContext::~EglContext() {
  if (h_->context != EGL_NO_CONTEXT) {
    const GLuint rbs[] = {h_->color, h_->depth};
    glDeleteFramebuffers(1, &h_->fbo);
    glDeleteRenderbuffers(2, rbs);
    eglMakeCurrent(h_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(h_->display, h_->context);
  }
  if (h_->display != EGL_NO_DISPLAY) {
    std::lock_guard<std::mutex> lock(DisplayMutex());
    if (--DisplayUsers()[h_->display] == 0) {
      DisplayUsers().erase(h_->display);
      eglTerminate(h_->display);
    }
  }
}

RenderStatus EglContext::Open(int width, int height, std::unique_ptr<EglContext>* out) {
  if (Disabled()) {
    return RenderStatus::Failure(RenderError::kNoEglDevice,
                                 NoEglDeviceMessage(std::string(kDisableEnv) + " is set"));
  }
  std::unique_ptr<EglContext> ctx(new EglContext());
  Handles& h = *ctx->h_;
  std::string tried;
  {
    std::lock_guard<std::mutex> lock(DisplayMutex());
    h.display = OpenDisplay(&tried);
    if (h.display != EGL_NO_DISPLAY) ++DisplayUsers()[h.display];
  }
  if (h.display == EGL_NO_DISPLAY) {
    return RenderStatus::Failure(RenderError::kNoEglDevice, NoEglDeviceMessage(tried));
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    return RenderStatus::Failure(RenderError::kNoEglDevice,
                                 NoEglDeviceMessage("the EGL display has no desktop OpenGL API"));
  }
  const char* display_ext = eglQueryString(h.display, EGL_EXTENSIONS);
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  const EGLint config_attribs[] = {EGL_RED_SIZE,  8, EGL_GREEN_SIZE,      8,
                                   EGL_BLUE_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_NONE};
  if (eglChooseConfig(h.display, config_attribs, &config, 1, &num_configs) != EGL_TRUE ||
      num_configs < 1) {
    if (!HasExtension(display_ext, "EGL_KHR_no_config_context")) {
      return RenderStatus::Failure(RenderError::kNoEglDevice,
                                   NoEglDeviceMessage("no EGL config with desktop OpenGL"));
    }
    config = nullptr;  // EGL_NO_CONFIG_KHR
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    3,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  h.context = eglCreateContext(h.display, config, EGL_NO_CONTEXT, context_attribs);
  if (h.context == EGL_NO_CONTEXT) {
    return RenderStatus::Failure(
        RenderError::kNoEglDevice,
        NoEglDeviceMessage("eglCreateContext for OpenGL 3.3 core failed (" +
                           EglErrorName(eglGetError()) + ")"));
  }
  if (eglMakeCurrent(h.display, EGL_NO_SURFACE, EGL_NO_SURFACE, h.context) != EGL_TRUE) {
    return RenderStatus::Failure(
        RenderError::kNoEglDevice,
        NoEglDeviceMessage("eglMakeCurrent without a surface failed (" +
                           EglErrorName(eglGetError()) + "; needs EGL_KHR_surfaceless_context)"));
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  ctx->renderer_ = renderer != nullptr ? renderer : "unknown";
  ctx->width_ = width;
  ctx->height_ = height;

  glGenFramebuffers(1, &h.fbo);
  glGenRenderbuffers(1, &h.color);
  glGenRenderbuffers(1, &h.depth);
  glBindFramebuffer(GL_FRAMEBUFFER, h.fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, h.color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, h.color);
  glBindRenderbuffer(GL_RENDERBUFFER, h.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, h.depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return RenderStatus::Failure(RenderError::kGlFailure,
                                 "the offscreen framebuffer is incomplete on " + ctx->renderer_);
  }
  ctx->BindFramebuffer();
  *out = std::move(ctx);
  return {};
}

void EglContext::BindFramebuffer() {
  glBindFramebuffer(GL_FRAMEBUFFER, h_->fbo);
  glViewport(0, 0, width_, height_);
}

void EglContext::Clear(float r, float g, float b) {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void EglContext::ReadRgb(Image* image) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, h_->fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const size_t row = static_cast<size_t>(width_) * 3;
  h_->rows.resize(row * static_cast<size_t>(height_));
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, h_->rows.data());
  image->Resize(width_, height_);
  for (int y = 0; y < height_; ++y) {  // GL rows are bottom-up.
    std::memcpy(image->at(0, y), h_->rows.data() + row * static_cast<size_t>(height_ - 1 - y), row);
  }
  BindFramebuffer();
}

}  // namespace ukemi

#include "raster/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "raster/resources.h"

namespace lx::raster {

namespace {

constexpr GLenum kMaxAnisotropyLimit = 0x84FF;  // GL_MAX_TEXTURE_MAX_ANISOTROPY

bool has_word(const char* list, const char* word) {
  if (!list) return false;
  size_t n = std::strlen(word);
  for (const char* p = list; (p = std::strstr(p, word)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// EGL displays are never terminated. Contexts on one platform share the
// same EGLDisplay, and eglTerminate would end every context on it; and
// Mesa's driver, unloaded by the last eglTerminate, leaves blocks behind
// that only its globals pointed to (LeakSanitizer then reports them). An
// initialised display is a per-process singleton, so keeping it costs
// nothing: eglInitialize on it again is a no-op.

std::string egl_error(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", what, eglGetError());
  return buf;
}

Capabilities query_caps() {
  Capabilities c;
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  c.vendor = str(GL_VENDOR);
  c.renderer = str(GL_RENDERER);
  c.version = str(GL_VERSION);
  c.s3tc = epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc");
  if (epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") ||
      epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic")) {
    GLfloat a = 1.0f;
    glGetFloatv(kMaxAnisotropyLimit, &a);
    c.max_anisotropy = std::max(1.0f, a);
  }
  glGetIntegerv(GL_MAX_SAMPLES, &c.max_samples);
  glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &c.max_uniform_block_size);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &c.max_texture_size);
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &c.uniform_buffer_offset_alignment);
  c.uniform_buffer_offset_alignment = std::max(c.uniform_buffer_offset_alignment, 16);
  GLint comps = 1024;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &comps);
  c.max_fragment_uniform_vectors = comps / 4;
  c.max_samples = std::max(1, c.max_samples);
  while (glGetError() != GL_NO_ERROR) {
  }
  return c;
}

}  // namespace

ShaderLimits shader_limits(const Capabilities& caps) {
  ShaderLimits l;
  // 48 bytes a light: GL's guaranteed 16 KiB holds 256 (class 1), 48 KiB
  // holds 1024 (class 2).
  l.light_buffer_classes = caps.max_uniform_block_size >= 1024 * 48 ? 3 : 2;
  l.list_capacity = 256;
  return l;
}

struct Context::Impl {
  std::string platform;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;  // a 1x1 pbuffer where surfaceless contexts are missing
  GLFWwindow* window = nullptr;
  Capabilities caps;
  std::unique_ptr<ContextResources> resources;

  void make_current() {
    if (window) {
      if (glfwGetCurrentContext() != window) glfwMakeContextCurrent(window);
    } else if (eglGetCurrentContext() != context) {
      if (!eglMakeCurrent(display, surface, surface, context)) throw Error(egl_error("eglMakeCurrent"));
    }
  }
  void init_resources() {
    caps = query_caps();
    resources = std::make_unique<ContextResources>(caps, shader_limits(caps));
  }
  ~Impl() {
    if (window || context != EGL_NO_CONTEXT) {
      try {
        make_current();
        resources.reset();
      } catch (const std::exception&) {
        (void)resources.release();  // the GL objects went with the context
      }
    }
    if (window) {
      glfwDestroyWindow(window);
      glfwTerminate();
    }
    if (display != EGL_NO_DISPLAY) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
      if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    }
  }
};

namespace {

// One EGL display to try: a 3.3 core context on it, or the reason why not.
bool try_egl(Context::Impl& impl, EGLDisplay d, const char* name, std::string& why) {
  if (d == EGL_NO_DISPLAY) {
    why += std::string(name) + ": no display; ";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) {
    why += std::string(name) + ": " + egl_error("eglInitialize") + "; ";
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why += std::string(name) + ": " + egl_error("eglBindAPI(OpenGL)") + "; ";
    return false;
  }
  const char* ext = eglQueryString(d, EGL_EXTENSIONS);
  bool surfaceless = has_word(ext, "EGL_KHR_surfaceless_context");
  EGLint cfg_attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(d, cfg_attrs, &cfg, 1, &n)) n = 0;
  if (n == 0 && !(surfaceless && has_word(ext, "EGL_KHR_no_config_context"))) {
    why += std::string(name) + ": no OpenGL config; ";
    return false;
  }
  EGLint ctx_attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(d, n ? cfg : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attrs);
  if (ctx == EGL_NO_CONTEXT) {
    why += std::string(name) + ": " + egl_error("eglCreateContext(3.3 core)") + "; ";
    return false;
  }
  EGLSurface surf = EGL_NO_SURFACE;
  if (!surfaceless && n) {
    EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surf = eglCreatePbufferSurface(d, cfg, pb);
  }
  if (!eglMakeCurrent(d, surf, surf, ctx)) {
    why += std::string(name) + ": " + egl_error("eglMakeCurrent") + "; ";
    if (surf != EGL_NO_SURFACE) eglDestroySurface(d, surf);
    eglDestroyContext(d, ctx);
    return false;
  }
  impl.display = d;
  impl.context = ctx;
  impl.surface = surf;
  impl.platform = name;
  return true;
}

}  // namespace

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::~Context() = default;

std::unique_ptr<Context> Context::headless(EglPlatform platform) {
  auto impl = std::make_unique<Impl>();
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  bool platform_base = has_word(client, "EGL_EXT_platform_base");
  std::string why;
  bool ok = false;
  auto want = [&](EglPlatform p) { return platform == EglPlatform::Auto || platform == p; };

  if (!ok && want(EglPlatform::Surfaceless)) {
    if (platform_base && has_word(client, "EGL_MESA_platform_surfaceless"))
      ok = try_egl(*impl, eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                   "egl-surfaceless", why);
    else
      why += "egl-surfaceless: EGL_MESA_platform_surfaceless missing; ";
  }
  if (!ok && want(EglPlatform::Device)) {
    if (platform_base && has_word(client, "EGL_EXT_platform_device") && has_word(client, "EGL_EXT_device_enumeration")) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (eglQueryDevicesEXT(16, devices, &count))
        for (EGLint i = 0; i < count && !ok; ++i)
          ok = try_egl(*impl, eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), "egl-device", why);
      if (!ok && count == 0) why += "egl-device: no devices; ";
    } else {
      why += "egl-device: EGL_EXT_platform_device missing; ";
    }
  }
  if (!ok && want(EglPlatform::Default)) ok = try_egl(*impl, eglGetDisplay(EGL_DEFAULT_DISPLAY), "egl-default", why);
  if (!ok) throw Error("no headless OpenGL 3.3 core context: " + why);
  impl->init_resources();
  return std::unique_ptr<Context>(new Context(std::move(impl)));
}

std::unique_ptr<Context> Context::window(int width, int height, const std::string& title) {
#if defined(__GLIBC__)
  // A window draws frame after frame, and software GL (llvmpipe) frees its
  // per-frame scene at the heap's top each time: keep that memory instead of
  // trimming it and faulting it in again (every window, lx view's included).
  mallopt(M_TOP_PAD, 64 << 20);
#endif
  glfwSetErrorCallback(nullptr);
  if (!glfwInit()) {
    const char* msg = nullptr;
    glfwGetError(&msg);
    throw Error(std::string("cannot open a window: ") + (msg ? msg : "glfwInit failed"));
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w) {
    const char* msg = nullptr;
    glfwGetError(&msg);
    glfwTerminate();
    throw Error(std::string("cannot open a window: ") + (msg ? msg : "glfwCreateWindow failed"));
  }
  auto impl = std::make_unique<Impl>();
  impl->window = w;
  impl->platform = "glfw";
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  impl->init_resources();
  return std::unique_ptr<Context>(new Context(std::move(impl)));
}

void Context::make_current() { impl_->make_current(); }
const Capabilities& Context::caps() const { return impl_->caps; }
const std::string& Context::platform() const { return impl_->platform; }
void* Context::glfw_window() const { return impl_->window; }
ContextResources& Context::resources() { return *impl_->resources; }

}  // namespace lx::raster

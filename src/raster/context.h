// An OpenGL 3.3 core context: headless through EGL (no display needed; Mesa's
// surfaceless platform, else EGL_EXT_platform_device, else the default
// display) or a GLFW window. Each context keeps its own compiled programs
// and resident textures, shared by the renderers made on it.
#pragma once

#include <memory>
#include <string>

namespace lx::raster {

enum class EglPlatform { Auto, Surfaceless, Device, Default };

struct Capabilities {
  std::string vendor, renderer, version;
  bool s3tc = false;          // GL_EXT_texture_compression_s3tc
  float max_anisotropy = 1.0f;  // 1 without EXT/ARB_texture_filter_anisotropic
  int max_samples = 1;
  int max_uniform_block_size = 16384;
  int max_texture_size = 2048;
  int max_fragment_uniform_vectors = 256;
  int uniform_buffer_offset_alignment = 256;
};

struct ContextResources;  // programs, textures, samplers (internal)

class Context {
 public:
  // Throws lx::Error when no platform gives a 3.3 core context.
  static std::unique_ptr<Context> headless(EglPlatform platform = EglPlatform::Auto);
  // Throws lx::Error when GLFW cannot open a window (no display, say).
  static std::unique_ptr<Context> window(int width, int height, const std::string& title);

  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  void make_current();
  const Capabilities& caps() const;
  // "egl-surfaceless", "egl-device", "egl-default" or "glfw".
  const std::string& platform() const;
  // The GLFWwindow*, or nullptr for a headless context.
  void* glfw_window() const;
  ContextResources& resources();

  struct Impl;  // opaque

 private:
  explicit Context(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lx::raster

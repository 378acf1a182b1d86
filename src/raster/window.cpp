#include "raster/window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "raster/context.h"
#include "raster/renderer.h"

namespace lx::raster {

namespace {

struct Input {
  double scroll = 0.0;
};

void on_scroll(GLFWwindow* w, double, double dy) { static_cast<Input*>(glfwGetWindowUserPointer(w))->scroll += dy; }

}  // namespace

void run_window(const scene::Scene& scene, scene::TextureDecoder decoder, RasterOptions options,
                const std::string& title) {
  auto context = Context::window(options.width, options.height, title);
  auto* win = static_cast<GLFWwindow*>(context->glfw_window());
  Renderer renderer(*context, scene, std::move(decoder));
  for (const std::string& w : renderer.warnings()) std::fprintf(stderr, "lx: warning: %s\n", w.c_str());
  Input input;
  glfwSetWindowUserPointer(win, &input);
  glfwSetScrollCallback(win, on_scroll);

  scene::Camera cam = scene.camera;
  glm::vec3 up = glm::dot(cam.up, cam.up) > 0 ? glm::normalize(cam.up) : glm::vec3(0, 0, 1);
  double last_x = 0, last_y = 0, last_t = glfwGetTime(), title_t = last_t;
  glfwGetCursorPos(win, &last_x, &last_y);
  bool keys_before[GLFW_KEY_LAST + 1] = {};
  auto pressed = [&](int key) {  // on the key going down
    bool now = glfwGetKey(win, key) == GLFW_PRESS;
    bool edge = now && !keys_before[key];
    keys_before[key] = now;
    return edge;
  };
  int msaa_on = std::max(options.msaa, 4);

  while (!glfwWindowShouldClose(win)) {
    glfwPollEvents();
    double t = glfwGetTime(), dt = std::min(t - last_t, 0.1);
    last_t = t;
    double x, y;
    glfwGetCursorPos(win, &x, &y);
    float dx = float(x - last_x), dy = float(y - last_y);
    last_x = x, last_y = y;

    glm::vec3 offset = cam.position - cam.target;
    float dist = std::max(glm::length(offset), 1.0f);
    glm::vec3 fwd = -offset / dist;
    glm::vec3 right = glm::normalize(glm::cross(fwd, up));
    if (glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      // Yaw about the up axis, pitch about the right axis, kept off the poles.
      float yaw = -dx * 0.005f, pitch = -dy * 0.005f;
      glm::vec3 o = offset;
      o = o * std::cos(yaw) + glm::cross(up, o) * std::sin(yaw) + up * glm::dot(up, o) * (1 - std::cos(yaw));
      glm::vec3 r = glm::normalize(glm::cross(-o, up));
      glm::vec3 p = o * std::cos(pitch) + glm::cross(r, o) * std::sin(pitch) + r * glm::dot(r, o) * (1 - std::cos(pitch));
      if (std::abs(glm::dot(glm::normalize(p), up)) < 0.99f) o = p;
      cam.position = cam.target + o;
    }
    if (glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
        glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) {
      glm::vec3 cam_up = glm::cross(right, fwd);
      glm::vec3 pan = (-right * dx + cam_up * dy) * dist * 0.002f;
      cam.position += pan, cam.target += pan;
    }
    if (input.scroll != 0.0) {
      float k = std::pow(0.85f, float(input.scroll));
      cam.position = cam.target + (cam.position - cam.target) * k;
      input.scroll = 0.0;
    }
    float speed = float(dt) * (glfwGetKey(win, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 2000.0f : 400.0f);
    glm::vec3 move(0.0f);
    if (glfwGetKey(win, GLFW_KEY_W) == GLFW_PRESS) move += fwd;
    if (glfwGetKey(win, GLFW_KEY_S) == GLFW_PRESS) move -= fwd;
    if (glfwGetKey(win, GLFW_KEY_D) == GLFW_PRESS) move += right;
    if (glfwGetKey(win, GLFW_KEY_A) == GLFW_PRESS) move -= right;
    if (glfwGetKey(win, GLFW_KEY_E) == GLFW_PRESS) move += up;
    if (glfwGetKey(win, GLFW_KEY_Q) == GLFW_PRESS) move -= up;
    cam.position += move * speed, cam.target += move * speed;

    if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(win, GLFW_TRUE);
    if (pressed(GLFW_KEY_F1)) options.debug_lights = !options.debug_lights;
    if (pressed(GLFW_KEY_F2)) options.glow = !options.glow;
    if (pressed(GLFW_KEY_F3)) options.light_mode = scene::LightMode((int(options.light_mode) + 1) % 3);
    if (pressed(GLFW_KEY_F4)) options.attenuation = scene::Attenuation((int(options.attenuation) + 1) % 3);
    if (pressed(GLFW_KEY_F5)) options.msaa = options.msaa > 1 ? 1 : msaa_on;

    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    if (fw > 0 && fh > 0) {
      options.width = fw, options.height = fh;
      renderer.draw(cam, options);
      renderer.present(fw, fh);
      glfwSwapBuffers(win);
    }
    if (t - title_t > 0.5) {
      title_t = t;
      const RenderStats& s = renderer.stats();
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s - %.1f ms, %zu draws, %zu lights, %s, %s%s%s", title.c_str(), s.frame_ms,
                    s.draw_calls, s.lights_uploaded, std::string(scene::light_mode_name(options.light_mode)).c_str(),
                    std::string(scene::attenuation_name(options.attenuation)).c_str(),
                    options.debug_lights ? ", debug" : "", options.glow ? ", glow" : "");
      glfwSetWindowTitle(win, buf);
    }
  }
}

}  // namespace lx::raster

#include "renderer/window.h"

#include "renderer/gl.h"

#include <GLFW/glfw3.h>

namespace bumplab {
namespace {

std::string glfwReason() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown reason";
}

// What the driver gives when asked for no particular version, for the message when 3.3 core
// fails: a hidden window with GLFW's default hints, asked for GL_VERSION and GL_RENDERER.
std::string whatTheDriverOffers() {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  GLFWwindow* probe = glfwCreateWindow(16, 16, "bumplab", nullptr, nullptr);
  if (!probe) return "no OpenGL context at all (" + glfwReason() + ")";
  glfwMakeContextCurrent(probe);
  using GetString = const unsigned char* (*)(unsigned);
  const auto getString = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString"));
  auto text = [&](unsigned name) {
    const unsigned char* t = getString ? getString(name) : nullptr;
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string("?");
  };
  const std::string offers = "OpenGL " + text(0x1F02) + ", " + text(0x1F01);  // GL_VERSION, GL_RENDERER
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(probe);
  return offers;
}

}  // namespace

Window::Window(int width, int height, const std::string& title) {
  if (!glfwInit()) throw NoDisplayError("no display: " + glfwReason());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS needs it; harmless elsewhere
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = glfwReason();
    const std::string offers = whatTheDriverOffers();
    glfwTerminate();
    throw GlContextError("could not open an OpenGL 3.3 core window (" + reason + "); the driver offers " + offers +
                         "; bumplab needs OpenGL 3.3 core or newer");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw GlContextError("glad could not load OpenGL entry points from GLFW");
  }
  try {
    description_ = checkGlVersion("GLFW window");
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

void Window::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

void Window::present(const RenderTarget& target) {
  int w = 0, h = 0;
  framebufferSize(w, h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, target.width(), target.height(), 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  reportGlError("Window::present");
}

void Window::toggleFullscreen() {
  if (glfwGetWindowMonitor(window_)) {
    glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedW_, windowedH_, 0);
    return;
  }
  glfwGetWindowPos(window_, &windowedX_, &windowedY_);
  glfwGetWindowSize(window_, &windowedW_, &windowedH_);
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  if (!monitor) return;
  const GLFWvidmode* mode = glfwGetVideoMode(monitor);
  glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

}  // namespace bumplab

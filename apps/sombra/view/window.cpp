#include "window.hpp"

#include <cstdlib>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <fmt/format.h>

namespace sombra::cli::view {
namespace {

std::string glfwProblem() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "no description";
}

bool unset(const char* variable) {
  const char* value = std::getenv(variable);
  return !value || !*value;
}

}  // namespace

void requireDisplay() {
  if (unset("DISPLAY") && unset("WAYLAND_DISPLAY"))
    throw std::runtime_error("view: no display: DISPLAY is not set; run under X11 or xvfb-run");
}

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
  requireDisplay();
  if (!glfwInit()) throw std::runtime_error(fmt::format("view: no display: GLFW cannot start ({})", glfwProblem()));
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw std::runtime_error("view: the Vulkan loader has no window-system (surface) support here");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string problem = glfwProblem();
    glfwTerminate();
    throw std::runtime_error(fmt::format("view: cannot open a window ({})", problem));
  }
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace sombra::cli::view

#pragma once
// The viewer's GLFW window, made for Vulkan (no client API), with the checks that name why no
// window can be had: no display, GLFW failing to open it, no Vulkan window-system support.
#include <cstdint>
#include <string>

struct GLFWwindow;

namespace sombra::cli::view {

// Throws std::runtime_error when neither DISPLAY nor WAYLAND_DISPLAY is set: checked before the
// scene loads, so that a missing display is reported at once.
void requireDisplay();

class Window {
 public:
  // Throws std::runtime_error naming the problem.
  Window(uint32_t width, uint32_t height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace sombra::cli::view

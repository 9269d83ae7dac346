#pragma once
// The viewer's camera: fly (WASD moves, Q/E down and up, dragging the mouse turns) or orbit
// (dragging turns around the scene's centre, the wheel zooms). Until input moves it, the camera
// is exactly the one it started from, so that a viewer frame equals the CLI's of that camera.
#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra::cli::view {

enum class CameraMode { Fly, Orbit };

// What moved since the last frame.
struct CameraInput {
  glm::vec3 move{0.0f};  // fly: right, up, forward, each in [-1, 1]
  glm::vec2 drag{0.0f};  // mouse pixels dragged (x right, y down)
  float wheel = 0.0f;    // wheel steps (> 0 towards the scene)
  float seconds = 0.0f;  // since the last frame
};

class CameraControl {
 public:
  CameraControl(const Camera& start, const Bounds& sceneBounds);

  const Camera& camera() const { return camera_; }
  void set(const Camera& camera) { camera_ = camera; }
  CameraMode mode() const { return mode_; }
  void setMode(CameraMode mode) { mode_ = mode; }
  // Applies one frame's input; no input leaves the camera unchanged.
  void update(const CameraInput& input);

 private:
  void turn(const glm::vec2& drag);
  void orbit(const glm::vec2& drag, float wheel);

  Camera camera_;
  CameraMode mode_ = CameraMode::Fly;
  glm::vec3 centre_;
  float speed_;  // fly speed, scene units per second
};

}  // namespace sombra::cli::view

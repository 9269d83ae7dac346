#pragma once
// The light as a handle in the view: a disc drawn (Dear ImGui, behind the panel) where the point
// light projects, dragged with the left button in the plane through it parallel to the image.
#include <glm/glm.hpp>

#include "projection.hpp"

namespace sombra::cli::view {

class LightHandle {
 public:
  // Draws the handle and moves `light` (a point light, w > 0; others have no handle) while it is
  // dragged; returns whether it holds the mouse, which the camera then leaves alone.
  bool update(glm::vec4& light, const ViewProjection& projection);

 private:
  bool dragging_ = false;
};

}  // namespace sombra::cli::view

#pragma once
// The GPU view of a camera, matching PinholeRays exactly: row 0 at the top, pixel centres at +0.5.
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

// Push constants of the G-buffer pass (128 bytes, the guaranteed minimum).
struct ViewConstants {
  // Homogeneous world point (X, w) to clip space: x, y as the pinhole image, clip z = near * w and
  // clip w = view depth, so depth = near / view depth (reversed, infinite far plane: the dark caps
  // at infinity land on depth 0; nearer is greater).
  glm::mat4 viewProjection;
  glm::vec4 origin;   // w: size of one pixel on the image plane at distance 1
  glm::vec4 forward;  // w: half width of that image plane
  glm::vec4 right;    // w: half height
  glm::vec4 up;       // w: the near plane's distance
};

// `near` > 0 is the distance of the near clipping plane.
ViewConstants viewConstants(const Camera& camera, uint32_t width, uint32_t height, float near);

// Distance from the camera to the corners of the near plane's rectangle, per unit of its distance:
// 1 / cos of the frustum's corner angle.
inline float nearCornerScale(const ViewConstants& view) {
  return std::sqrt(1.0f + view.forward.w * view.forward.w + view.right.w * view.right.w);
}

}  // namespace sombra::gpu

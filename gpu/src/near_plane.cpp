#include "near_plane.hpp"

#include <cmath>

#include <fmt/format.h>

#include "sombra/gpu/input_names.hpp"
#include "sombra/util/error.hpp"
#include "view.hpp"

namespace sombra::gpu {
namespace {

// Relative to the scene's diagonal where nothing is nearer; the reversed float depth (near / view
// depth) keeps its relative precision at any distance, so a nearer plane costs none.
constexpr float kRelativeNear = 1e-4f;
// The nearest geometry's distance is a lower bound computed in double; this keeps the near
// rectangle's corners clear of it through the float rounding of the corner angle and of the clip
// coordinates, and the G-buffer's pushed depths below 1.
constexpr double kMargin = 1.0 / 1024.0;
// Depths (near / view depth) below this lose float's relative precision near its normal range.
constexpr double kSmallestDepth = 0x1p-100;

}  // namespace

float nearPlane(SceneResources& scene, const Camera& camera, uint32_t width, uint32_t height) {
  const Bounds& box = scene.bounds();
  const float diagonal = box.diagonal();
  const float preferred = kRelativeNear * (diagonal > 0.0f ? diagonal : 1.0f);
  const glm::dvec3 eye(camera.position);
  const double nearest = scene.triangleTree().nearestDistance(eye);
  if (!std::isfinite(nearest)) return preferred;
  const ViewConstants view = viewConstants(camera, width, height, 1.0f);
  const double clear = nearest / double(nearCornerScale(view)) * (1.0 - kMargin);
  const glm::vec3 world = scene.frame().toWorld(camera.position);
  if (!(clear > 0.0))
    throw InputError(input::kCamera, fmt::format("the camera at ({}, {}, {}) touches the scene's geometry: no near "
                                                 "plane can show its view",
                                                 world.x, world.y, world.z));
  const glm::dvec3 far = glm::max(glm::abs(glm::dvec3(box.min) - eye), glm::abs(glm::dvec3(box.max) - eye));
  if (clear < kSmallestDepth * glm::length(far))
    throw InputError(input::kCamera, fmt::format("the camera at ({}, {}, {}) is {} from the nearest triangle, too "
                                                 "close for the depths of the scene's farthest parts ({} away) in float",
                                                 world.x, world.y, world.z, nearest, glm::length(far)));
  return std::min(preferred, float(clear));
}

}  // namespace sombra::gpu

#pragma once
// World points to pixels of a view, in the PinholeRays convention every renderer shares, and
// lines drawn into an RGB image: what the overlays are made of.
#include <array>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "sombra/image/image.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli::view {

using Rgb = std::array<uint8_t, 3>;

class ViewProjection {
 public:
  ViewProjection(const Camera& camera, uint32_t width, uint32_t height);

  // Image position (pixels from the top-left corner) of `point`; nothing behind the near plane.
  std::optional<glm::vec2> project(const glm::vec3& point) const;
  // The part of segment a-b in front of the near plane, projected; nothing if none is. The
  // homogeneous form takes points at infinity (w = 0), as shadow volumes extrude to.
  std::optional<std::array<glm::vec2, 2>> projectSegment(const glm::vec3& a, const glm::vec3& b) const;
  std::optional<std::array<glm::vec2, 2>> projectSegment(const glm::vec4& a, const glm::vec4& b) const;
  // Moves `point` in the plane through it parallel to the image by `pixels` (x right, y down).
  glm::vec3 moveInImagePlane(const glm::vec3& point, const glm::vec2& pixels) const;

 private:
  float depth(const glm::vec3& point) const { return glm::dot(point - rays_.origin(), rays_.forward()); }
  // Depth times w, less the near plane's: > 0 in front of it.
  float clipDistance(const glm::vec4& p) const;
  glm::vec2 projectInFront(const glm::vec4& p) const;

  PinholeRays rays_;
};

// Draws the segment a-b (pixel coordinates) one pixel wide, clipped to the image (RGB).
void drawLine(Image& image, const glm::vec2& a, const glm::vec2& b, const Rgb& colour);

}  // namespace sombra::cli::view

#include "sombra/reference/reference_comparison.hpp"

#include <array>
#include <stdexcept>

#include "sombra/reference/light_facing.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "sombra/reference/shadow_tracer.hpp"

namespace sombra {
namespace {

// Whether p lies in triangle abc (in its plane), by the signs of the sub-areas in double.
bool insideTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  return glm::dot(glm::cross(b - a, p - a), n) >= 0.0 && glm::dot(glm::cross(c - b, p - b), n) >= 0.0 &&
         glm::dot(glm::cross(a - c, p - c), n) >= 0.0;
}

}  // namespace

ReferenceComparison compareWithReference(const EmbreeScene& embree, const Scene& scene, const Camera& camera,
                                         const glm::vec4& light, const GBuffer& gbuffer,
                                         const std::vector<uint8_t>& mask) {
  const uint32_t width = gbuffer.width;
  if (mask.size() != size_t(width) * gbuffer.height || gbuffer.triangle.size() != mask.size())
    throw std::invalid_argument("compareWithReference: the mask and the G-buffer differ in size");
  ReferenceComparison r;
  r.reference = traceShadowMask(embree, gbuffer.position, gbuffer.triangle, light, nullptr, width);
  const std::vector<uint8_t> facing = facingLightMask(scene, gbuffer, light, camera.position);
  std::vector<uint8_t> compared = mask;
  for (size_t i = 0; i < compared.size(); ++i) {
    if (gbuffer.triangle[i] == GBuffer::kNoHit) continue;
    ++r.surfacePixels;
    if (facing[i])
      ++r.comparedPixels;
    else
      compared[i] = r.reference[i];
  }
  r.mask = compareMasks(width, gbuffer.height, r.reference, compared);
  if (r.mask.differing == r.mask.differingNearBoundary) return r;

  // The few differing pixels away from image boundaries: look inside their footprints.
  const PinholeRays rays(camera, width, gbuffer.height);
  for (uint32_t i = 0; i < compared.size(); ++i) {
    if (compared[i] == r.reference[i]) continue;
    const int x = int(i % width), y = int(i / width);
    bool boundary = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx >= 0 && yy >= 0 && xx < int(width) && yy < int(gbuffer.height))
          boundary = boundary || r.reference[size_t(yy) * width + size_t(xx)] != r.reference[i];
      }
    if (boundary) continue;
    const uint32_t triangle = gbuffer.triangle[i];
    const glm::uvec3& t = scene.triangles[triangle];
    const glm::dvec3 a(scene.positions[t[0]]), b(scene.positions[t[1]]), c(scene.positions[t[2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    bool inPixel = !insideTriangle(glm::dvec3(gbuffer.position[i]), a, b, c);
    std::vector<glm::vec3> corners;
    const glm::dvec3 origin(rays.origin());
    for (const auto& [cx, cy] : std::array<std::array<float, 2>, 4>{{{0, 0}, {1, 0}, {0, 1}, {1, 1}}}) {
      const glm::dvec3 d(rays.direction(float(x) + cx, float(y) + cy));
      const double denominator = glm::dot(n, d);
      if (denominator == 0.0) continue;
      corners.emplace_back(origin + d * (glm::dot(n, a - origin) / denominator));
    }
    if (!inPixel && !corners.empty()) {
      const std::vector<uint8_t> at =
          traceShadowMask(embree, corners, std::vector<uint32_t>(corners.size(), triangle), light);
      for (const uint8_t v : at) inPixel = inPixel || v != r.reference[i];
    }
    if (inPixel)
      ++r.differingBoundaryInPixel;
    else
      r.elsewhere.push_back(i);
  }
  return r;
}

}  // namespace sombra

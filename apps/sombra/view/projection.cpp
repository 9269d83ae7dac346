#include "projection.hpp"

#include <algorithm>
#include <cmath>

namespace sombra::cli::view {
namespace {

// Points closer than this fraction of a unit in front of the camera are clipped.
constexpr float kNearDepth = 1e-3f;

}  // namespace

ViewProjection::ViewProjection(const Camera& camera, uint32_t width, uint32_t height) : rays_(camera, width, height) {}

float ViewProjection::clipDistance(const glm::vec4& p) const {
  return glm::dot(glm::vec3(p) - rays_.origin() * p.w, rays_.forward()) - kNearDepth * p.w;
}

glm::vec2 ViewProjection::projectInFront(const glm::vec4& p) const {
  const glm::vec3 d = glm::vec3(p) - rays_.origin() * p.w;
  const float z = glm::dot(d, rays_.forward());
  return glm::vec2((glm::dot(d, rays_.right()) / z + rays_.halfWidth()) / rays_.pixelScale(),
                   (rays_.halfHeight() - glm::dot(d, rays_.up()) / z) / rays_.pixelScale());
}

std::optional<glm::vec2> ViewProjection::project(const glm::vec3& point) const {
  const glm::vec4 p(point, 1.0f);
  if (clipDistance(p) <= 0.0f) return std::nullopt;
  return projectInFront(p);
}

std::optional<std::array<glm::vec2, 2>> ViewProjection::projectSegment(const glm::vec3& a, const glm::vec3& b) const {
  return projectSegment(glm::vec4(a, 1.0f), glm::vec4(b, 1.0f));
}

std::optional<std::array<glm::vec2, 2>> ViewProjection::projectSegment(const glm::vec4& a, const glm::vec4& b) const {
  // The clip distance is linear along the homogeneous segment: cut it where it reaches a small
  // positive value, so that the kept end projects to a finite point.
  const float da = clipDistance(a), db = clipDistance(b);
  const float keep = kNearDepth * 1e-3f * std::max({std::abs(a.w), std::abs(b.w), 1.0f});
  if (da <= keep && db <= keep) return std::nullopt;
  glm::vec4 p = a, q = b;
  if (da <= keep) p = a + (b - a) * ((keep - da) / (db - da));
  if (db <= keep) q = b + (a - b) * ((keep - db) / (da - db));
  return std::array<glm::vec2, 2>{projectInFront(p), projectInFront(q)};
}

glm::vec3 ViewProjection::moveInImagePlane(const glm::vec3& point, const glm::vec2& pixels) const {
  const float z = std::max(depth(point), kNearDepth);
  return point + (pixels.x * rays_.pixelScale() * z) * rays_.right() - (pixels.y * rays_.pixelScale() * z) * rays_.up();
}

void drawLine(Image& image, const glm::vec2& a, const glm::vec2& b, const Rgb& colour) {
  // Clip to a margin around the image first so that far-away endpoints do not make long loops.
  const glm::vec2 lo(-1.0f), hi(float(image.width) + 1.0f, float(image.height) + 1.0f);
  float t0 = 0.0f, t1 = 1.0f;
  const glm::vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12f) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return;
      continue;
    }
    float tLo = (lo[axis] - a[axis]) / d[axis], tHi = (hi[axis] - a[axis]) / d[axis];
    if (tLo > tHi) std::swap(tLo, tHi);
    t0 = std::max(t0, tLo);
    t1 = std::min(t1, tHi);
    if (t0 > t1) return;
  }
  const glm::vec2 p = a + t0 * d, q = a + t1 * d;
  const int steps = int(std::ceil(std::max(std::abs(q.x - p.x), std::abs(q.y - p.y)))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const glm::vec2 at = p + (q - p) * (float(s) / float(steps));
    const int x = int(std::floor(at.x)), y = int(std::floor(at.y));
    if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) continue;
    uint8_t* rgb = &image.pixels[(size_t(y) * image.width + size_t(x)) * 3];
    std::copy(colour.begin(), colour.end(), rgb);
  }
}

}  // namespace sombra::cli::view

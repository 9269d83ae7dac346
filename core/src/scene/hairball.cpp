// hairball:N (procedural.hpp): open tubes along smooth random curves inside a ball.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "portable_random.hpp"
#include "procedural_layouts.hpp"
#include "scene_builder.hpp"
#include "staging.hpp"

namespace sombra {
namespace {

constexpr uint32_t kRadialSegments = 6;
constexpr uint32_t kLengthSegments = 48;
constexpr uint32_t kControlPoints = 6;
constexpr double kBallRadius = 5.0;
constexpr double kTubeRadius = 0.04;
const glm::dvec3 kBallCenter(0.0, kBallRadius + 1.0, 0.0);

static_assert(2 * kRadialSegments * kLengthSegments == kHairballTubeTriangles);

// Uniform in the ball by rejection from its bounding cube.
glm::dvec3 pointInBall(std::mt19937& rng) {
  for (;;) {
    const double x = uniform(rng, -1.0, 1.0);
    const double y = uniform(rng, -1.0, 1.0);
    const double z = uniform(rng, -1.0, 1.0);
    if (x * x + y * y + z * z <= 1.0) return kBallCenter + kBallRadius * glm::dvec3(x, y, z);
  }
}

struct CurvePoint {
  glm::dvec3 position;
  glm::dvec3 tangent;  // derivative, not normalized
};

// Uniform cubic B-spline at t in [0, kControlPoints - 3]; it stays in the convex hull of its
// control points, hence in the ball.
CurvePoint bspline(const std::array<glm::dvec3, kControlPoints>& p, double t) {
  const uint32_t k = std::min(static_cast<uint32_t>(t), kControlPoints - 4);
  const double u = t - k;
  const double u2 = u * u, u3 = u2 * u;
  const double b0 = (1 - u) * (1 - u) * (1 - u) / 6, b1 = (3 * u3 - 6 * u2 + 4) / 6;
  const double b2 = (-3 * u3 + 3 * u2 + 3 * u + 1) / 6, b3 = u3 / 6;
  const double d0 = -(1 - u) * (1 - u) / 2, d1 = (3 * u2 - 4 * u) / 2;
  const double d2 = (-3 * u2 + 2 * u + 1) / 2, d3 = u2 / 2;
  return {b0 * p[k] + b1 * p[k + 1] + b2 * p[k + 2] + b3 * p[k + 3],
          d0 * p[k] + d1 * p[k + 1] + d2 * p[k + 2] + d3 * p[k + 3]};
}

// Any unit vector perpendicular to unit `t`.
glm::dvec3 perpendicular(const glm::dvec3& t) {
  const glm::dvec3 axis = std::abs(t.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(t, axis));
}

// One tube: rings of kRadialSegments vertices around the curve, framed by parallel transport so
// the tube does not twist; triangles wound outwards.
void appendTube(SceneBuilder& builder, const std::array<glm::dvec3, kControlPoints>& control, uint32_t index) {
  builder.beginMesh(fmt::format("tube {}", index), paletteColor(index));
  glm::dvec3 tangent(1, 0, 0), normal(0, 1, 0);
  for (uint32_t ring = 0; ring <= kLengthSegments; ++ring) {
    const CurvePoint c = bspline(control, double{kControlPoints - 3} * ring / kLengthSegments);
    // A zero derivative (measure-zero event) keeps the previous frame.
    if (glm::length(c.tangent) > 0.0) tangent = glm::normalize(c.tangent);
    const glm::dvec3 projected = normal - glm::dot(normal, tangent) * tangent;
    normal = ring == 0 || glm::length(projected) == 0.0 ? perpendicular(tangent) : glm::normalize(projected);
    const glm::dvec3 binormal = glm::cross(tangent, normal);
    for (uint32_t j = 0; j < kRadialSegments; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / kRadialSegments;
      builder.vertex(c.position + kTubeRadius * (std::cos(angle) * normal + std::sin(angle) * binormal));
    }
  }
  for (uint32_t ring = 0; ring < kLengthSegments; ++ring) {
    for (uint32_t j = 0; j < kRadialSegments; ++j) {
      const uint32_t next = (j + 1) % kRadialSegments;
      const uint32_t a = ring * kRadialSegments + j, b = ring * kRadialSegments + next;
      const uint32_t c = a + kRadialSegments, d = b + kRadialSegments;
      builder.triangle(a, b, c);
      builder.triangle(b, d, c);
    }
  }
}

}  // namespace

Scene makeHairball(uint32_t tubes) {
  Scene scene;
  SceneBuilder builder(scene);
  builder.reserve(uint64_t{tubes} * kRadialSegments * (kLengthSegments + 1) + 4,
                  uint64_t{tubes} * kHairballTubeTriangles + 2);
  scene.meshes.reserve(uint64_t{tubes} + 1);
  std::mt19937 rng(5489u + tubes);
  std::array<glm::dvec3, kControlPoints> control;
  for (uint32_t i = 0; i < tubes; ++i) {
    for (auto& p : control) p = pointInBall(rng);
    appendTube(builder, control, i);
  }
  stageObjects(scene, 0.0f);
  return scene;
}

}  // namespace sombra

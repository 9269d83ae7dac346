#include "shadow_maps/shadow_map_layers.hpp"

#include <algorithm>
#include <cmath>

namespace sombra::gpu {
namespace {

// Culling volumes are widened by this factor so that rounding never culls a layer a sample uses.
constexpr float kSlack = 1.001f;

// Whether a point of `f` lies in the half-space of points at most `margin` behind the plane
// through `apex` with normal `a` (a corner does if any point does).
bool reachesHalfSpace(const Frustum& f, const glm::vec3& apex, const glm::vec3& a, float margin) {
  for (const glm::vec3& c : f.corners)
    if (glm::dot(c - apex, a) >= -margin) return true;
  return false;
}

}  // namespace

uint32_t layerCount(ShadowMapKind kind) {
  switch (kind) {
    case ShadowMapKind::Spot: return 1;
    case ShadowMapKind::Cube: return 6;
    case ShadowMapKind::Paraboloid: return 2;
  }
  return 1;
}

float texelAngle(ShadowMapKind kind, float tanHalf, uint32_t size) {
  switch (kind) {
    case ShadowMapKind::Spot: return 2.0f * tanHalf / float(size);
    case ShadowMapKind::Cube: return 2.0f / float(size);
    case ShadowMapKind::Paraboloid: return 4.0f / float(size);
  }
  return 0.0f;
}

LayerBasis basisAlong(const glm::vec3& axis) {
  const glm::vec3 a = glm::normalize(axis);
  // The world axis least aligned with `a` makes a well-conditioned cross product.
  const glm::vec3 m = glm::abs(a);
  const glm::vec3 helper = m.x <= m.y && m.x <= m.z ? glm::vec3(1, 0, 0)
                           : m.y <= m.z              ? glm::vec3(0, 1, 0)
                                                     : glm::vec3(0, 0, 1);
  const glm::vec3 s = glm::normalize(glm::cross(helper, a));
  return {s, glm::cross(a, s), a};
}

LayerCulling::LayerCulling(const Scene& scene, ShadowMapKind kind, ShadowMapCulling culling)
    : kind_(kind), culling_(culling), bounds_(scene.bounds()), triangleCount_(uint32_t(scene.triangles.size())) {
  if (culling_ == ShadowMapCulling::None) return;
  for (const MeshRange& mesh : scene.meshes) {
    if (mesh.triangleCount == 0) continue;
    Bounds b;
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t)
      for (int k = 0; k < 3; ++k) b.extend(scene.positions[scene.triangles[t][k]]);
    Sphere sphere{mesh.firstTriangle, mesh.triangleCount, b.center(), 0.0f};
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t)
      for (int k = 0; k < 3; ++k)
        sphere.radius = std::max(sphere.radius, glm::length(scene.positions[scene.triangles[t][k]] - sphere.centre));
    sphere.radius = sphere.radius * kSlack + 1e-6f * b.diagonal();
    spheres_.push_back(sphere);
  }
}

LayerCulling::Frame LayerCulling::cull(const glm::vec3& light, const LayerBasis& basis, float tanHalfSpot,
                                       float normalOffset, const ViewConstants& view) const {
  const uint32_t layers = layerCount(kind_);
  const uint32_t all = (1u << layers) - 1u;
  Frame frame;
  if (culling_ == ShadowMapCulling::None || bounds_.empty()) {
    frame.activeLayers = all;
    if (triangleCount_ > 0) frame.draws.push_back({0, triangleCount_, all});
    return frame;
  }
  float reach = 0.0f;  // farthest distance of the scene from the light
  for (int i = 0; i < 8; ++i)
    reach = std::max(reach, glm::length(glm::vec3((i & 1) ? bounds_.max.x : bounds_.min.x,
                                                  (i & 2) ? bounds_.max.y : bounds_.min.y,
                                                  (i & 4) ? bounds_.max.z : bounds_.min.z) -
                                        light));
  // The lookups move samples by up to `margin` along their normals: every culling volume grows by it.
  const float margin = normalOffset * reach * kSlack + 1e-6f * bounds_.diagonal();
  reach = reach * kSlack + 2.0f * margin;

  // Per layer: a pyramid (spot, cube face) or a half-space (paraboloid), grown by the margin. A
  // pyramid whose side planes are at angle atan(tanHalf) to its axis grows by the margin when its
  // apex moves back by margin * sqrt(1 + tanHalf^2) / tanHalf.
  std::vector<Frustum> pyramids;
  std::vector<glm::vec3> axes;
  for (uint32_t layer = 0; layer < layers; ++layer) {
    LayerBasis b = basis;
    float tanHalf = tanHalfSpot;
    if (kind_ == ShadowMapKind::Cube) {
      const uint32_t k = layer / 2;
      b = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
      b.a[k] = layer % 2 ? -1.0f : 1.0f;
      b.s[(k + 1) % 3] = 1.0f;
      b.t[(k + 2) % 3] = 1.0f;
      tanHalf = 1.0f;
    } else if (kind_ == ShadowMapKind::Paraboloid && layer == 1) {
      b = {-basis.s, basis.t, -basis.a};
    }
    axes.push_back(b.a);
    if (kind_ == ShadowMapKind::Paraboloid) continue;
    const float back = margin * std::sqrt(1.0f + tanHalf * tanHalf) / tanHalf;
    pyramids.push_back(pyramid(light - back * b.a, b.s, b.t, b.a, tanHalf * kSlack, tanHalf * kSlack, reach + back));
  }
  const auto sphereReaches = [&](uint32_t layer, const Sphere& sphere) {
    if (kind_ == ShadowMapKind::Paraboloid)
      return glm::dot(sphere.centre - light, axes[layer]) >= -(sphere.radius + margin);
    return mayIntersectSphere(pyramids[layer], sphere.centre, sphere.radius);
  };

  frame.activeLayers = all;
  if (culling_ == ShadowMapCulling::Frustum) {
    frame.activeLayers = 0;
    const std::optional<Frustum> seen = viewFrustum(view, bounds_);
    for (uint32_t layer = 0; seen && layer < layers; ++layer) {
      const bool reached = kind_ == ShadowMapKind::Paraboloid ? reachesHalfSpace(*seen, light, axes[layer], margin)
                                                              : intersects(pyramids[layer], *seen);
      if (reached) frame.activeLayers |= 1u << layer;
    }
  }
  for (const Sphere& sphere : spheres_) {
    uint32_t mask = 0;
    for (uint32_t layer = 0; layer < layers; ++layer)
      if ((frame.activeLayers >> layer & 1u) && sphereReaches(layer, sphere)) mask |= 1u << layer;
    if (mask == 0) continue;
    LayerDraw* last = frame.draws.empty() ? nullptr : &frame.draws.back();
    if (last && last->layers == mask && last->firstTriangle + last->triangleCount == sphere.firstTriangle)
      last->triangleCount += sphere.triangleCount;
    else
      frame.draws.push_back({sphere.firstTriangle, sphere.triangleCount, mask});
  }
  return frame;
}

}  // namespace sombra::gpu

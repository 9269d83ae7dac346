#pragma once
// What the GPU tests of the closed parts (sombra/topology/closed_parts.hpp) share on the
// spheres:NxM scenes: the lights that take each rule, and one frame's work counts.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/gpu/renderer.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::test {

// A point light inside the scene's first mesh (a sphere), off its centre: that part keeps the
// triangles facing away from it.
inline glm::vec4 lightInsideFirstMesh(const Scene& scene) {
  Bounds sphere;
  for (uint32_t t = 0; t < scene.meshes[0].triangleCount; ++t)
    for (int c = 0; c < 3; ++c) sphere.extend(scene.positions[scene.triangles[scene.meshes[0].firstTriangle + t][c]]);
  return glm::vec4(sphere.center() + glm::vec3(0.1f, 0.2f, 0.05f), 1.0f);
}

// The scene's own point light (outside the spheres: they keep their light-facing triangles), one
// inside the first sphere and a directional light.
inline std::vector<glm::vec4> closedPartLights(const Scene& scene) {
  return {scene.light, lightInsideFirstMesh(scene), glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)};
}

// The work counters of one frame of `options`, counting on, for `view`.
inline std::map<std::string, double> frameWorkCounts(gpu::Renderer& renderer, const Scene& scene, uint32_t width,
                                                     uint32_t height, gpu::MethodOptions options,
                                                     const gpu::FrameView& view) {
  options.workCounters = true;
  return renderer.renderPath(scene, width, height, options, {view}, 1).frameCounts.at(0);
}

}  // namespace sombra::test

#pragma once
// Scenes built by hand for the reference tests, with exactly known geometry.
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra::test {

// Appends the quad a b c d (in order around it) as two triangles and one mesh range; `flip`
// reverses the winding of the second triangle, as soups do.
inline void addQuad(Scene& scene, const char* name, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
                    bool flip = false) {
  const auto base = uint32_t(scene.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) scene.positions.push_back(p);
  const auto first = uint32_t(scene.triangles.size());
  scene.triangles.push_back({base, base + 1, base + 2});
  if (flip) scene.triangles.push_back({base, base + 3, base + 2});
  else scene.triangles.push_back({base, base + 2, base + 3});
  scene.meshes.push_back({name, first, 2, glm::vec3(0.8f)});
}

// A camera at `position` looking at `target`, y up, 50 degrees of vertical field of view.
inline Camera lookingAt(const glm::vec3& position, const glm::vec3& target) {
  Camera c;
  c.position = position;
  c.direction = target - position;
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  c.fovYDegrees = 50.0f;
  return c;
}

inline constexpr float kGroundHalf = 10.0f;    // ground: y = 0, |x|, |z| <= 10
inline constexpr float kOccluderHalf = 1.0f;   // occluder: y = kOccluderY, |x|, |z| <= 1
inline constexpr float kOccluderY = 1.0f;

// Ground quad (triangles 0, 1, the second wound the other way) and a floating square occluder
// (triangles 2, 3) parallel to it, seen obliquely from above so that the far ground edge and
// the sky beyond it are in view.
inline Scene groundAndOccluder(const glm::vec4& light) {
  Scene scene;
  scene.name = "ground-and-occluder";
  const float g = kGroundHalf, o = kOccluderHalf, y = kOccluderY;
  addQuad(scene, "ground", {-g, 0, -g}, {g, 0, -g}, {g, 0, g}, {-g, 0, g}, true);
  addQuad(scene, "occluder", {-o, y, -o}, {o, y, -o}, {o, y, o}, {-o, y, o});
  scene.light = light;
  scene.camera.position = {0.0f, 9.0f, 9.0f};
  scene.camera.direction = {0.0f, -1.0f, -1.0f};
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  scene.camera.fovYDegrees = 50.0f;
  return scene;
}

// A plane through the origin with normal `normal`, tessellated into cells x cells quads
// (2 triangles each) over [-half, half]^2 of its own coordinates.
inline Scene tessellatedPlane(const glm::vec3& normal, uint32_t cells, float half) {
  Scene scene;
  scene.name = "tessellated-plane";
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 u = glm::normalize(glm::cross(n, glm::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 v = glm::cross(n, u);
  for (uint32_t j = 0; j <= cells; ++j)
    for (uint32_t i = 0; i <= cells; ++i) {
      const float a = -half + 2.0f * half * float(i) / float(cells);
      const float b = -half + 2.0f * half * float(j) / float(cells);
      scene.positions.push_back(a * u + b * v);
    }
  for (uint32_t j = 0; j < cells; ++j)
    for (uint32_t i = 0; i < cells; ++i) {
      const uint32_t p = j * (cells + 1) + i;
      scene.triangles.push_back({p, p + 1, p + cells + 2});
      scene.triangles.push_back({p, p + cells + 2, p + cells + 1});
    }
  scene.meshes.push_back({"plane", 0, uint32_t(scene.triangles.size()), glm::vec3(0.8f)});
  scene.camera.position = 6.0f * n + 0.5f * u;
  scene.camera.direction = -n;
  scene.camera.up = v;
  return scene;
}

// A closed convex polyhedron: a latitude-longitude sphere of `radius` around `centre` with
// `rings` x `segments` cells, its triangles wound at random as in a soup.
inline Scene convexSphere(const glm::vec3& centre, float radius, uint32_t rings, uint32_t segments) {
  Scene scene;
  scene.name = "convex-sphere";
  const float pi = 3.14159265358979f;
  scene.positions.push_back(centre + glm::vec3(0.0f, radius, 0.0f));
  for (uint32_t r = 1; r < rings; ++r)
    for (uint32_t s = 0; s < segments; ++s) {
      const float theta = pi * float(r) / float(rings), phi = 2.0f * pi * float(s) / float(segments);
      scene.positions.push_back(centre + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                                            std::sin(theta) * std::sin(phi)));
    }
  scene.positions.push_back(centre - glm::vec3(0.0f, radius, 0.0f));
  const auto south = uint32_t(scene.positions.size() - 1);
  const auto ring = [&](uint32_t r, uint32_t s) { return 1 + (r - 1) * segments + s % segments; };
  uint32_t flip = 12345u;
  const auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    flip = flip * 1103515245u + 12345u;
    if (flip & 0x10000u) scene.triangles.push_back({a, c, b});
    else scene.triangles.push_back({a, b, c});
  };
  for (uint32_t s = 0; s < segments; ++s) {
    add(0, ring(1, s + 1), ring(1, s));
    add(south, ring(rings - 1, s), ring(rings - 1, s + 1));
    for (uint32_t r = 1; r + 1 < rings; ++r) {
      add(ring(r, s), ring(r, s + 1), ring(r + 1, s + 1));
      add(ring(r, s), ring(r + 1, s + 1), ring(r + 1, s));
    }
  }
  scene.meshes.push_back({"sphere", 0, uint32_t(scene.triangles.size()), glm::vec3(0.8f)});
  scene.camera.position = centre + glm::vec3(0.3f, 0.8f, 3.0f) * radius;
  scene.camera.direction = centre - scene.camera.position;
  scene.camera.fovYDegrees = 40.0f;
  return scene;
}

}  // namespace sombra::test

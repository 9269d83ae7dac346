#pragma once
// A scene in a frame near its own geometry: CAD models sit 10^5..10^7 units from the origin, where
// float planes and view matrices keep few bits for their shapes.
#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra {

struct LocalFrame {
  glm::dvec3 origin{0.0};  // world position of the frame's origin
  Scene scene;             // positions, camera and light minus origin

  glm::vec3 toLocal(const glm::vec3& world) const { return glm::vec3(glm::dvec3(world) - origin); }
  // Homogeneous lights: w = 0 directions are unchanged.
  glm::vec4 toLocal(const glm::vec4& light) const {
    return glm::vec4(glm::dvec4(light) - glm::dvec4(origin * double(light.w), 0.0));
  }
  glm::vec3 toWorld(const glm::vec3& local) const { return glm::vec3(glm::dvec3(local) + origin); }
};

// The origin is chosen per axis so that every position's subtraction is exact: the bound nearest
// to 0 of an axis whose positions all lie within a factor 2 of it (Sterbenz), else 0. The local
// scene is then the same point set moved, and a scene, camera and light translated together by a
// representable T (every moved position exact) give the same local scene bit for bit.
LocalFrame toLocalFrame(const Scene& scene);

}  // namespace sombra

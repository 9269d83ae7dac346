#pragma once
// Light, ground and camera shared by the procedural scenes (procedural.hpp).
#include <cstdint>

#include "sombra/scene/scene.hpp"

namespace sombra {

// Point light above and to the side of `objects`:
// center + (0.2 dx, dy + 0.5 max(dx, dz), 0.3 dz, w = 1), so it is higher than every object.
glm::vec4 overheadLight(const Bounds& objects);

// Appends the ground quad (last mesh, "ground", facing +y) at height groundY, which must be at or
// below every position, covering the objects' footprint and the shadow of their bounding box cast by
// scene.light (a point light higher than every position), plus a margin of a quarter of its size.
void addGround(Scene& scene, float groundY);
// Appends the mesh "ground": the quad [lo.x, hi.x] x [lo.y, hi.y] in x, z at height groundY, facing +y.
void appendGroundQuad(Scene& scene, const glm::dvec2& lo, const glm::dvec2& hi, float groundY);

// The usual finish of a procedural scene whose objects are all in place: scene.light =
// overheadLight(objects), addGround(scene, groundY), camera = defaultCamera of the whole scene.
void stageObjects(Scene& scene, float groundY);

// Colour of the i-th object of a scene, cycling through a small palette.
glm::vec3 paletteColor(uint64_t i);

}  // namespace sombra

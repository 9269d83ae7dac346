#pragma once
// The invariants every Scene handed to the other modules satisfies (see scene.hpp).
#include "sombra/scene/scene.hpp"

namespace sombra {

// Throws InputError(scene.name, ...) naming the first broken invariant: no triangles, a non-finite
// position (with its index), a triangle index >= positions.size() (with the triangle's index),
// meshes that do not cover the triangles in order without gaps or overlaps, a light that is not
// finite or is all zero, or a camera that is not finite, has a zero direction, an up vector
// parallel to it, or a field of view outside (0, 180) degrees.
void validateScene(const Scene& scene);

}  // namespace sombra

#pragma once
// The scenes of procedural.hpp, from already checked parameters. Each returns a scene with
// objects, ground, light and camera; the caller sets the name.
#include <cstdint>

#include "sombra/scene/scene.hpp"

namespace sombra {

class SceneBuilder;

// The spheres of spheres:NxM, without ground, light or camera.
void appendSphereGrid(SceneBuilder& builder, Scene& scene, uint32_t columns, uint32_t rows, uint32_t segments);

Scene makeSphereGrid(uint32_t columns, uint32_t rows, uint32_t segments);
Scene makeRandomSpheres(uint32_t count, uint32_t segments);
Scene makeHairball(uint32_t tubes);
Scene makeStack(uint32_t plates);
Scene makeCubeEdge();
Scene makeBoxOnGround();
Scene makeDefaultScene();

// Triangles per hairball tube (6 radial x 48 lengthwise segments, two triangles each).
inline constexpr uint32_t kHairballTubeTriangles = 576;

}  // namespace sombra

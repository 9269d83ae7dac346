#include "sombra/scene/local_frame.hpp"

namespace sombra {

LocalFrame toLocalFrame(const Scene& scene) {
  LocalFrame f;
  const Bounds b = scene.bounds();
  if (!scene.positions.empty())
    for (int c = 0; c < 3; ++c) {
      if (b.min[c] > 0.0f && b.max[c] <= 2.0f * b.min[c]) f.origin[c] = b.min[c];
      if (b.max[c] < 0.0f && b.min[c] >= 2.0f * b.max[c]) f.origin[c] = b.max[c];
    }
  f.scene = scene;
  for (glm::vec3& p : f.scene.positions) p = f.toLocal(p);
  f.scene.camera.position = f.toLocal(scene.camera.position);
  f.scene.light = f.toLocal(scene.light);
  return f;
}

}  // namespace sombra

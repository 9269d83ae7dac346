#include "triangle_planes.hpp"

#include <vector>

#include "compute_stage.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::gpu {

Buffer uploadTrianglePlanes(const Context& context, const Scene& scene) {
  std::vector<glm::vec4> planes(scene.triangles.size());
  for (size_t t = 0; t < planes.size(); ++t) {
    const glm::uvec3& i = scene.triangles[t];
    planes[t] = trianglePlane(scene.positions[i.x], scene.positions[i.y], scene.positions[i.z]);
  }
  return uploadStorage(context, planes, {}, "triangle planes");
}

}  // namespace sombra::gpu

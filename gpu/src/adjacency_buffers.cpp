#include "adjacency_buffers.hpp"

#include <vector>

#include "compute_stage.hpp"

namespace sombra::gpu {

AdjacencyBuffers::AdjacencyBuffers(const Context& context, const EdgeAdjacency& adjacency)
    : instanceCount(adjacency.instanceCount()),
      triangleCount(uint32_t(adjacency.trianglePlanes.size())),
      oppositeCount(uint32_t(adjacency.oppositeTriangle.size())) {
  std::vector<glm::uvec4> instanceData(instanceCount);
  for (uint32_t i = 0; i < instanceCount; ++i) {
    const uint32_t e = adjacency.instanceEdge[i];
    const uint32_t first = adjacency.instanceFirstOpposite[i];
    instanceData[i] = {adjacency.edgeA[e], adjacency.edgeB[e], first, adjacency.instanceFirstOpposite[i + 1] - first};
  }
  std::vector<glm::ivec2> oppositeData(oppositeCount);
  for (size_t k = 0; k < oppositeData.size(); ++k)
    oppositeData[k] = {int(adjacency.oppositeTriangle[k]), int(adjacency.oppositeOrder[k])};
  std::vector<glm::vec4> vertexData;
  vertexData.reserve(adjacency.vertices.size());
  for (const glm::vec3& v : adjacency.vertices) vertexData.emplace_back(v, 1.0f);
  std::vector<glm::uvec4> sortedData;
  sortedData.reserve(triangleCount);
  for (const glm::uvec3& s : adjacency.sortedTriangles) sortedData.emplace_back(s, 0u);

  using Usage = vk::BufferUsageFlagBits;
  instances = uploadStorage(context, instanceData, {}, "edge instances");
  opposites = uploadStorage(context, oppositeData, {}, "opposite vertices");
  planes = uploadStorage(context, adjacency.trianglePlanes, {}, "triangle planes");
  vertices = uploadStorage(context, vertexData, Usage::eVertexBuffer, "welded vertices");
  sorted = uploadStorage(context, sortedData, {}, "sorted triangles");
}

}  // namespace sombra::gpu

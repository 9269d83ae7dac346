#include "adjacency_buffers.hpp"

#include <vector>

#include "compute_stage.hpp"

namespace sombra::gpu {
namespace {

// The five buffers' contents, in the layouts of adjacency_buffers.hpp.
struct AdjacencyData {
  std::vector<glm::uvec4> instances;
  std::vector<glm::ivec2> opposites;
  std::vector<glm::vec4> vertices;
  std::vector<glm::uvec4> sorted;

  explicit AdjacencyData(const EdgeAdjacency& adjacency) {
    const uint32_t instanceCount = adjacency.instanceCount();
    instances.resize(instanceCount);
    for (uint32_t i = 0; i < instanceCount; ++i) {
      const uint32_t e = adjacency.instanceEdge[i];
      const uint32_t first = adjacency.instanceFirstOpposite[i];
      instances[i] = {adjacency.edgeA[e], adjacency.edgeB[e], first, adjacency.instanceFirstOpposite[i + 1] - first};
    }
    opposites.resize(adjacency.oppositeTriangle.size());
    for (size_t k = 0; k < opposites.size(); ++k)
      opposites[k] = {int(adjacency.oppositeTriangle[k]), int(adjacency.oppositeOrder[k])};
    vertices.reserve(adjacency.vertices.size());
    for (const glm::vec3& v : adjacency.vertices) vertices.emplace_back(v, 1.0f);
    sorted.reserve(adjacency.sortedTriangles.size());
    for (const glm::uvec3& s : adjacency.sortedTriangles) sorted.emplace_back(s, 0u);
  }
};

template <class T>
void write(const Context& context, const Buffer& buffer, const std::vector<T>& values) {
  if (!values.empty()) context.writeBuffer(buffer, values.data(), values.size() * sizeof(T));
}

}  // namespace

AdjacencyBuffers::AdjacencyBuffers(const Context& context, const EdgeAdjacency& adjacency)
    : instanceCount(adjacency.instanceCount()),
      triangleCount(uint32_t(adjacency.trianglePlanes.size())),
      oppositeCount(uint32_t(adjacency.oppositeTriangle.size())),
      vertexCount(uint32_t(adjacency.vertices.size())) {
  const AdjacencyData data(adjacency);
  using Usage = vk::BufferUsageFlagBits;
  instances = uploadStorage(context, data.instances, {}, "edge instances");
  opposites = uploadStorage(context, data.opposites, {}, "opposite vertices");
  planes = uploadStorage(context, adjacency.trianglePlanes, {}, "triangle planes");
  vertices = uploadStorage(context, data.vertices, Usage::eVertexBuffer, "welded vertices");
  sorted = uploadStorage(context, data.sorted, {}, "sorted triangles");
}

bool AdjacencyBuffers::rewrite(const Context& context, const EdgeAdjacency& adjacency) {
  if (adjacency.instanceCount() != instanceCount || adjacency.trianglePlanes.size() != triangleCount ||
      adjacency.oppositeTriangle.size() != oppositeCount || adjacency.vertices.size() != vertexCount)
    return false;
  const AdjacencyData data(adjacency);
  write(context, instances, data.instances);
  write(context, opposites, data.opposites);
  write(context, planes, adjacency.trianglePlanes);
  write(context, vertices, data.vertices);
  write(context, sorted, data.sorted);
  return true;
}

}  // namespace sombra::gpu

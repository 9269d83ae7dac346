#include "scene_resources.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "compute_stage.hpp"
#include "sombra/octree/build.hpp"
#include "sombra/shadow_volume/overlap_bound.hpp"
#include "sombra/util/fnv_hash.hpp"

namespace sombra::gpu {
namespace {

uint32_t packLinear(const glm::vec3& color) {
  uint32_t packed = 0xff000000u;
  for (int c = 0; c < 3; ++c)
    packed |= uint32_t(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255.0f)) << (8 * c);
  return packed;
}

}  // namespace

uint64_t SceneResources::fingerprint(const Scene& scene) { return fingerprint(scene.positions, scene); }

uint64_t SceneResources::fingerprint(std::span<const glm::vec3> positions, const Scene& topology) {
  const Scene& scene = topology;
  Fnv1a64 hash;
  hash.add(positions.data(), positions.size() * sizeof(glm::vec3));
  hash.add(scene.triangles.data(), scene.triangles.size() * sizeof(glm::uvec3));
  for (const MeshRange& mesh : scene.meshes) {
    hash.addValue(mesh.firstTriangle);
    hash.addValue(mesh.triangleCount);
    hash.addValue(mesh.baseColor);
  }
  return hash.value();
}

SceneResources::SceneResources(const Context& context, const Scene& scene)
    : context_(context),
      fingerprint_(fingerprint(scene)),
      frame_(toLocalFrame(scene)),
      bounds_(frame_.scene.bounds()) {
  for (const glm::vec3& p : frame_.scene.positions)
    coordinateScale_ = std::max({coordinateScale_, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  using Usage = vk::BufferUsageFlagBits;
  const auto features = context.features();
  // Device addresses for rt's acceleration structures and dpsv's build (dpsv_insert.glslh).
  const auto geometryUsage =
      (features.has(DeviceFeature::BufferDeviceAddress) ? Usage::eShaderDeviceAddress : vk::BufferUsageFlags()) |
      (features.has(DeviceFeature::AccelerationStructure) ? Usage::eAccelerationStructureBuildInputReadOnlyKHR
                                                          : vk::BufferUsageFlags());
  positions_ = uploadStorage(context, frame_.scene.positions, Usage::eVertexBuffer | geometryUsage);
  triangles_ = uploadStorage(context, frame_.scene.triangles, Usage::eIndexBuffer | geometryUsage);
  std::vector<uint32_t> colors(frame_.scene.triangles.size(), packLinear(glm::vec3(0.8f)));
  for (const MeshRange& mesh : frame_.scene.meshes)
    std::fill_n(colors.begin() + mesh.firstTriangle, mesh.triangleCount, packLinear(mesh.baseColor));
  colors_ = uploadStorage(context, colors);
}

void SceneResources::checkPositions(std::span<const glm::vec3> world, size_t count) {
  if (world.size() != count)
    throw std::invalid_argument(fmt::format("{} positions given for a scene of {}", world.size(), count));
  for (size_t i = 0; i < world.size(); ++i) {
    const glm::vec3& p = world[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument(fmt::format("position {} ({}, {}, {}) is not finite", i, p.x, p.y, p.z));
  }
}

void SceneResources::updatePositions(std::span<const glm::vec3> world) {
  std::vector<glm::vec3>& local = frame_.scene.positions;
  checkPositions(world, local.size());
  for (size_t i = 0; i < world.size(); ++i) local[i] = frame_.toLocal(world[i]);
  fingerprint_ = fingerprint(world, frame_.scene);
  bounds_ = frame_.scene.bounds();
  coordinateScale_ = 0.0f;
  for (const glm::vec3& p : local)
    coordinateScale_ = std::max({coordinateScale_, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  context_.writeBuffer(positions_, local.data(), local.size() * sizeof(glm::vec3));

  // The welded order, hence every reference edge and plane, follows the positions: each
  // adjacency is built again into the object its users hold, its buffers rewritten in place where
  // the welding kept its counts (the same edges and opposite vertices).
  adjacencyInPlace_ = true;
  for (auto& [maxOpposites, adjacency] : adjacency_)
    *adjacency = buildAdjacency(frame_.scene, AdjacencyOptions{maxOpposites});
  for (auto& [maxOpposites, buffers] : adjacencyBuffers_)
    if (!buffers->rewrite(context_, *adjacency_.at(maxOpposites))) {
      adjacencyInPlace_ = false;
      *buffers = AdjacencyBuffers(context_, *adjacency_.at(maxOpposites));
    }
  octrees_.clear();
  overlapBounds_.clear();
  referee_.reset();
  closedParts_.reset();
  if (triangleTree_) triangleTree_ = std::make_unique<TriangleTree>(frame_.scene);
}

const EdgeAdjacency& SceneResources::adjacency(uint32_t maxOppositeVertices) {
  std::unique_ptr<EdgeAdjacency>& a = adjacency_[maxOppositeVertices];
  if (!a) a = std::make_unique<EdgeAdjacency>(buildAdjacency(frame_.scene, AdjacencyOptions{maxOppositeVertices}));
  return *a;
}

const AdjacencyBuffers& SceneResources::adjacencyBuffers(uint32_t maxOppositeVertices) {
  std::unique_ptr<AdjacencyBuffers>& b = adjacencyBuffers_[maxOppositeVertices];
  if (!b) b = std::make_unique<AdjacencyBuffers>(context_, adjacency(maxOppositeVertices));
  return *b;
}

const Octree& SceneResources::octree(const OctreeParameters& p) {
  const OctreeKey key{p.depth, p.scale, int(p.compression), p.smallGroupThreshold, p.outsideDepth, p.outsideFar};
  std::unique_ptr<Octree>& o = octrees_[key];
  if (!o) {
    OctreeBuildOptions options;
    options.quiet = true;
    o = std::make_unique<Octree>(buildOctree(adjacency(), bounds_, p, options));
  }
  return *o;
}

Scene SceneResources::worldScene() const {
  Scene world;
  world.positions.reserve(frame_.scene.positions.size());
  for (const glm::vec3& p : frame_.scene.positions) world.positions.push_back(frame_.toWorld(p));
  world.triangles = frame_.scene.triangles;
  return world;
}

const ExactReferee& SceneResources::referee() {
  if (!referee_) referee_ = std::make_unique<ExactReferee>(worldScene());
  return *referee_;
}

const ClosedParts& SceneResources::closedParts() {
  if (!closedParts_) closedParts_ = std::make_unique<ClosedParts>(worldScene());
  return *closedParts_;
}

uint32_t SceneResources::volumeOverlapBound(const glm::vec4& light) {
  constexpr size_t kKept = 8;
  for (const auto& [kept, bound] : overlapBounds_)
    if (kept == light) return bound;
  if (overlapBounds_.size() == kKept) overlapBounds_.erase(overlapBounds_.begin());
  overlapBounds_.emplace_back(light, sombra::volumeOverlapBound(frame_.scene.positions, frame_.scene.triangles, light));
  return overlapBounds_.back().second;
}

const TriangleTree& SceneResources::triangleTree() {
  if (!triangleTree_) triangleTree_ = std::make_unique<TriangleTree>(frame_.scene);
  return *triangleTree_;
}

}  // namespace sombra::gpu

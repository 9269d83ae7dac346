#include "triangle_bvh.hpp"

#include "filtered_sample.hpp"
#include "tile_kernels.hpp"
#include "rounding_modes.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <embree3/rtcore.h>
#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace sombra {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// What Embree's builder hands back: nodes and leaves in its thread-local memory, told apart by
// their first member.
struct BuildLeaf;
struct BuildNode {
  bool leaf = false;
  uint32_t count = 0;
  void* children[TriangleBvh::kWidth] = {};
  RTCBounds bounds[TriangleBvh::kWidth] = {};
  // Inner nodes (this one included), leaves and triangles of the subtree, once counted.
  uint32_t nodes = 0;
  uint32_t leaves = 0;
  uint32_t triangles = 0;
};
struct BuildLeaf {
  bool leaf = true;
  uint32_t count = 0;
  uint32_t ids[TriangleBvh::kMaxLeafSize] = {};
};

void* createNode(RTCThreadLocalAllocator allocator, unsigned int childCount, void*) {
  void* memory = rtcThreadLocalAlloc(allocator, sizeof(BuildNode), alignof(BuildNode));
  auto* node = new (memory) BuildNode;
  node->count = childCount;
  return node;
}

void setNodeChildren(void* node, void** children, unsigned int childCount, void*) {
  auto* n = static_cast<BuildNode*>(node);
  for (unsigned int i = 0; i < childCount; ++i) n->children[i] = children[i];
}

void setNodeBounds(void* node, const RTCBounds** bounds, unsigned int childCount, void*) {
  auto* n = static_cast<BuildNode*>(node);
  for (unsigned int i = 0; i < childCount; ++i) n->bounds[i] = *bounds[i];
}

void* createLeaf(RTCThreadLocalAllocator allocator, const RTCBuildPrimitive* primitives, size_t count, void*) {
  // Aligned as an inner node: the build reads every child's `leaf` through a BuildNode pointer.
  void* memory = rtcThreadLocalAlloc(allocator, sizeof(BuildLeaf), alignof(BuildNode));
  auto* leaf = new (memory) BuildLeaf;
  leaf->count = uint32_t(count);
  for (size_t i = 0; i < count; ++i) leaf->ids[i] = primitives[i].primID;
  return leaf;
}

// The sorted corners of a triangle, bit for bit: equal keys, the same three points.
struct CornerKey {
  std::array<uint32_t, 9> bits;
  bool operator==(const CornerKey& o) const { return bits == o.bits; }
};
CornerKey cornerKey(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  std::array<std::array<uint32_t, 3>, 3> corners;
  const glm::vec3* p[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      // +0 and -0 are the same point.
      const float v = (*p[k])[j] == 0.0f ? 0.0f : (*p[k])[j];
      std::memcpy(&corners[k][j], &v, sizeof(float));
    }
  std::sort(corners.begin(), corners.end());
  CornerKey key;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) key.bits[3 * k + j] = corners[k][j];
  return key;
}

// n in double: the corner differences round once (relative 2^-53), each product of them and the
// difference of the two products once more, so |n_double - n| <= 4 * 2^-53 * |a||b| summed per
// component (the magnitude cross product); rounding to float adds half an ulp of the float.
void setNormal(TriangleBvh::Triangle& t) {
  double a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = double(t.corner[1][k]) - double(t.corner[0][k]);
    b[k] = double(t.corner[2][k]) - double(t.corner[0][k]);
  }
  const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const double magnitude[3] = {std::abs(a[1] * b[2]) + std::abs(a[2] * b[1]),
                               std::abs(a[2] * b[0]) + std::abs(a[0] * b[2]),
                               std::abs(a[0] * b[1]) + std::abs(a[1] * b[0])};
  double error = 0.0;
  for (int k = 0; k < 3; ++k) {
    t.normal[k] = float(n[k]);
    error = std::max(error, std::abs(double(t.normal[k]) - n[k]) + 0x1p-50 * magnitude[k]);
  }
  float bound = float(error * (1.0 + 0x1p-20));
  if (double(bound) < error) bound = std::nextafter(bound, 1e30f);
  t.normalError = bound;
}

}  // namespace

TriangleBvh::TriangleBvh(const Scene& scene) {
  const auto start = std::chrono::steady_clock::now();
  const uint32_t count = uint32_t(scene.triangles.size());
  duplicateClass_.resize(count);
  // Collinear corners: no interior (exact predicate; corners are floats, exact as doubles).
  std::vector<uint8_t> usable(count, 0);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, count, 1 << 14), [&](const auto& r) {
    for (uint32_t t = r.begin(); t != r.end(); ++t) {
      const glm::uvec3 v = scene.triangles[t];
      const glm::vec3 a = scene.positions[v.x], b = scene.positions[v.y], c = scene.positions[v.z];
      usable[t] = !CGAL::collinear(Kernel::Point_3(a.x, a.y, a.z), Kernel::Point_3(b.x, b.y, b.z),
                                   Kernel::Point_3(c.x, c.y, c.z));
    }
  });
  // Exact duplicates occlude alike: only the lowest index of each class enters the tree.
  {
    std::vector<std::pair<CornerKey, uint32_t>> keys(count);
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, count, 1 << 14), [&](const auto& r) {
      for (uint32_t t = r.begin(); t != r.end(); ++t) {
        const glm::uvec3 v = scene.triangles[t];
        keys[t] = {cornerKey(scene.positions[v.x], scene.positions[v.y], scene.positions[v.z]), t};
      }
    });
    tbb::parallel_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
      return a.first.bits != b.first.bits ? a.first.bits < b.first.bits : a.second < b.second;
    });
    for (uint32_t i = 0; i < count; ++i) {
      const bool first = i == 0 || !(keys[i].first == keys[i - 1].first);
      duplicateClass_[keys[i].second] = first ? keys[i].second : duplicateClass_[keys[i - 1].second];
      if (!first) usable[keys[i].second] = 0;
    }
  }
  std::vector<RTCBuildPrimitive> primitives;
  primitives.reserve(count);
  for (uint32_t t = 0; t < count; ++t) {
    if (!usable[t]) continue;
    const glm::uvec3 v = scene.triangles[t];
    const glm::vec3 a = scene.positions[v.x], b = scene.positions[v.y], c = scene.positions[v.z];
    const glm::vec3 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    primitives.push_back({lo.x, lo.y, lo.z, 0u, hi.x, hi.y, hi.z, t});
  }
  if (primitives.empty()) {
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return;
  }

  // The builder's device and its nodes' memory, released however the build ends.
  struct Builder {
    RTCDevice device = rtcNewDevice(nullptr);
    RTCBVH bvh = device ? rtcNewBVH(device) : nullptr;
    ~Builder() {
      if (bvh) rtcReleaseBVH(bvh);
      if (device) rtcReleaseDevice(device);
    }
  } builder;
  if (!builder.bvh) throw std::runtime_error("Embree: cannot create a device for the BVH builder");
  RTCBuildArguments arguments = rtcDefaultBuildArguments();
  arguments.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
  arguments.maxBranchingFactor = kWidth;
  arguments.maxDepth = kMaxDepth - 1;  // a root that is a leaf gets a node above it
  arguments.minLeafSize = 1;
  // Leaves are costed by blocks of 4 triangles: fewer, fuller leaves for the same traversal.
  arguments.sahBlockSize = 4;
  arguments.maxLeafSize = kMaxLeafSize;
  arguments.traversalCost = 1.0f;
  arguments.intersectionCost = 1.0f;
  arguments.bvh = builder.bvh;
  arguments.primitives = primitives.data();
  arguments.primitiveCount = primitives.size();
  arguments.primitiveArrayCapacity = primitives.size();
  arguments.createNode = &createNode;
  arguments.setNodeChildren = &setNodeChildren;
  arguments.setNodeBounds = &setNodeBounds;
  arguments.createLeaf = &createLeaf;
  void* root = rtcBuildBVH(&arguments);
  const RTCError error = rtcGetDeviceError(builder.device);
  if (!root || error != RTC_ERROR_NONE)
    throw std::runtime_error(fmt::format("Embree rtcBuildBVH failed (error {})", int(error)));

  // A root that is a leaf gets a node of its own.
  BuildNode wrapper;
  const BuildNode* top = static_cast<const BuildNode*>(root);
  if (top->leaf) {
    wrapper.count = 1;
    wrapper.children[0] = root;
    RTCBounds& b = wrapper.bounds[0];
    b.lower_x = b.lower_y = b.lower_z = std::numeric_limits<float>::infinity();
    b.upper_x = b.upper_y = b.upper_z = -std::numeric_limits<float>::infinity();
    for (const RTCBuildPrimitive& p : primitives) {
      b.lower_x = std::min(b.lower_x, p.lower_x), b.lower_y = std::min(b.lower_y, p.lower_y);
      b.lower_z = std::min(b.lower_z, p.lower_z), b.upper_x = std::max(b.upper_x, p.upper_x);
      b.upper_y = std::max(b.upper_y, p.upper_y), b.upper_z = std::max(b.upper_z, p.upper_z);
    }
    top = &wrapper;
  }
  // Count every subtree, then flatten depth first: a node's inner descendants follow it, its
  // leaves' triangles take consecutive slots; subtrees are written in parallel.
  const auto countSubtrees = [&](const auto& self, BuildNode& node, uint32_t depth) -> void {
    if (depth >= kMaxDepth) throw std::runtime_error("TriangleBvh: Embree's builder made a tree deeper than its maximum");
    node.nodes = 1;
    node.leaves = 0;
    node.triangles = 0;
    for (uint32_t i = 0; i < node.count; ++i) {
      auto* child = static_cast<BuildNode*>(node.children[i]);
      if (child->leaf) {
        ++node.leaves;
        node.triangles += static_cast<const BuildLeaf*>(node.children[i])->count;
        continue;
      }
      self(self, *child, depth + 1);
      node.nodes += child->nodes;
      node.leaves += child->leaves;
      node.triangles += child->triangles;
    }
  };
  countSubtrees(countSubtrees, const_cast<BuildNode&>(*top), 0);
  nodes_.resize(top->nodes);
  triangles_.resize(top->triangles);
  leafCount_ = top->leaves;
  const auto emitLeaf = [&](const BuildLeaf& build, uint32_t first) {
    for (uint32_t i = 0; i < build.count; ++i) {
      Triangle& t = triangles_[first + i];
      const glm::uvec3 v = scene.triangles[build.ids[i]];
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) t.corner[c][k] = scene.positions[v[c]][k];
      t.id = build.ids[i];
      setNormal(t);
      t.unused[0] = t.unused[1] = 0.0f;
    }
    return kLeafBit | ((build.count - 1) << kCountShift) | first;
  };
  const auto emit = [&](const auto& self, const BuildNode& build, uint32_t nodeIndex, uint32_t firstTriangle) -> void {
    Node& node = nodes_[nodeIndex];
    for (int k = 0; k < 3; ++k)
      for (uint32_t i = 0; i < kWidth; ++i) {
        node.lower[k][i] = std::numeric_limits<float>::infinity();
        node.upper[k][i] = -std::numeric_limits<float>::infinity();
      }
    std::fill(std::begin(node.child), std::end(node.child), 0u);
    uint32_t childNodes[kWidth], childTriangles[kWidth];
    uint32_t nextNode = nodeIndex + 1, nextTriangle = firstTriangle;
    for (uint32_t i = 0; i < build.count; ++i) {
      const RTCBounds& b = build.bounds[i];
      const float lower[3] = {b.lower_x, b.lower_y, b.lower_z}, upper[3] = {b.upper_x, b.upper_y, b.upper_z};
      for (int k = 0; k < 3; ++k) {
        node.lower[k][i] = lower[k];
        node.upper[k][i] = upper[k];
      }
      const auto* child = static_cast<const BuildNode*>(build.children[i]);
      childNodes[i] = nextNode;
      childTriangles[i] = nextTriangle;
      if (child->leaf) {
        nextTriangle += static_cast<const BuildLeaf*>(build.children[i])->count;
      } else {
        nextNode += child->nodes;
        nextTriangle += child->triangles;
      }
    }
    const auto child = [&](uint32_t i) {
      const auto* c = static_cast<const BuildNode*>(build.children[i]);
      if (c->leaf) {
        node.child[i] = emitLeaf(*static_cast<const BuildLeaf*>(build.children[i]), childTriangles[i]);
      } else {
        node.child[i] = childNodes[i];
        self(self, *c, childNodes[i], childTriangles[i]);
      }
    };
    if (build.triangles > 16384)
      tbb::parallel_for(uint32_t(0), build.count, child);
    else
      for (uint32_t i = 0; i < build.count; ++i) child(i);
  };
  emit(emit, *top, 0, 0);
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

namespace tile_kernels {

int exactLightSide(const TriangleBvh::Triangle& t, const ShadowLight& light) {
  const ScopedNearestRounding nearest;
  const TriangleCorners corners{glm::vec3(t.corner[0][0], t.corner[0][1], t.corner[0][2]),
                                glm::vec3(t.corner[1][0], t.corner[1][1], t.corner[1][2]),
                                glm::vec3(t.corner[2][0], t.corner[2][1], t.corner[2][2])};
  const glm::vec4 homogeneous = light.directional
                                    ? glm::vec4(light.direction[0], light.direction[1], light.direction[2], 0.0f)
                                    : glm::vec4(light.point[0], light.point[1], light.point[2], 1.0f);
  // lightSideSign is the sign of n . (l - w v0), the opposite of det(v0 - L, v1 - L, v2 - L).
  float most = std::max({std::abs(homogeneous.x), std::abs(homogeneous.y), std::abs(homogeneous.z), std::abs(homogeneous.w)});
  for (const glm::vec3& c : corners) most = std::max({most, std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  const int side = lightSideSign(corners, homogeneous, most <= kStaticFilterLimit);
  return light.directional ? side : -side;
}

}  // namespace tile_kernels
}  // namespace sombra

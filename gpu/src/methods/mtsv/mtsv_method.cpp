#include "methods/mtsv/mtsv_method.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "light_constants.hpp"
#include "methods/mtsv/mtsv_constants.h"
#include "light_sides.hpp"
#include "texel_image_rows.hpp"
#include "texel_table_image.hpp"
#include "work_counters/work_counters.hpp"

namespace sombra::gpu {
namespace {

constexpr uint32_t kLeafSize = 8;  // triangle slots per leaf
// The rounding of the shader's segment-to-centre distance, in ulps of the largest coordinate
// involved (scene and light): a few operations of error each, with a wide safety factor.
constexpr float kMarginUlps = 256.0f;
// mtsv_traverse.comp.glsl's resources: an int light side per triangle, a texel ball per node and
// three texel corners per leaf slot (mtsv_constants.h: their images' widths).
constexpr uint64_t kSideBytes = sizeof(int32_t);
constexpr uint32_t kBallImageWidth = glsl::kBallsPerImageRow;
constexpr uint32_t kSlotImageWidth = 3 * glsl::kSlotsPerImageRow;
constexpr double kLargeFraction = 0.25;

using Constants = glsl::MtsvConstants;

// The smallest power of two >= n (n >= 1).
uint32_t powerOfTwoAtLeast(uint32_t n) {
  uint32_t p = 1;
  while (p < n) p *= 2;
  return p;
}

// A float radius no smaller than `exact`, slightly inflated.
float radiusAbove(double exact) {
  return std::nextafter(float(exact * (1.0 + 1e-6)), std::numeric_limits<float>::infinity());
}

// The ball of float centre at the middle of the points' bounds holding every one of them;
// radius -1 when there are none.
glm::vec4 enclosingBall(const std::vector<glm::dvec3>& points) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (points.empty()) return glm::vec4(0.0f, 0.0f, 0.0f, -1.0f);
  const glm::vec3 centre(0.5 * (lo + hi));
  double radius = 0.0;
  for (const glm::dvec3& p : points) radius = std::max(radius, glm::length(p - glm::dvec3(centre)));
  return glm::vec4(centre, radiusAbove(radius));
}

struct BallTree {
  uint32_t leafBase = 0;  // index of the first leaf node
  std::vector<glm::vec4> balls;
  std::vector<uint32_t> leafTriangles;  // leafSize slots per leaf, kNoTriangle where it has fewer
};

using glsl::kNoTriangle;

// The tree of mtsv_method.hpp: top down, a node's triangles (at most leafSize per leaf under it)
// split in two halves by their centroids along the longest axis of the centroids' bounds (ties by
// index: deterministic), until a node is a leaf; each node's ball around the corners of all its
// triangles (tighter than one around its children's balls).
BallTree buildBallTree(const Scene& scene, uint32_t leafSize) {
  const uint32_t count = uint32_t(scene.triangles.size());
  const auto cornerOf = [&](uint32_t t, int k) { return glm::dvec3(scene.positions[scene.triangles[t][k]]); };
  std::vector<glm::dvec3> centroids(count);
  for (uint32_t t = 0; t < count; ++t) centroids[t] = (cornerOf(t, 0) + cornerOf(t, 1) + cornerOf(t, 2)) / 3.0;
  // Large triangles (a corner farther from the centroid than kLargeFraction of the scene's
  // half-diagonal) first: they get the root's first subtree, so that the balls of the rest stay tight.
  const Bounds bounds = scene.bounds();
  const double largeReach = kLargeFraction * 0.5 * glm::length(glm::dvec3(bounds.max) - glm::dvec3(bounds.min));
  std::vector<uint32_t> order;
  order.reserve(count);
  std::vector<bool> isLarge(count);
  for (uint32_t t = 0; t < count; ++t) {
    double reach = 0.0;
    for (int k = 0; k < 3; ++k) reach = std::max(reach, glm::length(cornerOf(t, k) - centroids[t]));
    isLarge[t] = reach > largeReach;
  }
  for (const bool large : {true, false})
    for (uint32_t t = 0; t < count; ++t)
      if (isLarge[t] == large) order.push_back(t);
  const uint32_t largeCount = uint32_t(std::count(isLarge.begin(), isLarge.end(), true));
  const auto leavesFor = [&](uint32_t n) { return powerOfTwoAtLeast(std::max<uint32_t>((n + leafSize - 1) / leafSize, 1)); };
  const bool split = largeCount > 0 && largeCount < count;
  const uint32_t leaves = split ? 2 * std::max(leavesFor(largeCount), leavesFor(count - largeCount)) : leavesFor(count);
  BallTree tree;
  tree.leafBase = leaves - 1;
  tree.leafTriangles.assign(uint64_t(leaves) * leafSize, kNoTriangle);
  // (node, first, end) of `order`; a node of m leaves holds at most m * leafSize triangles.
  struct Range {
    uint32_t node, first, end;
  };
  std::vector<Range> pending;
  if (split) pending = {{1, 0, largeCount}, {2, largeCount, count}};
  else pending = {{0, 0, count}};
  tree.balls.assign(2 * leaves - 1, glm::vec4(0.0f, 0.0f, 0.0f, -1.0f));
  std::vector<glm::dvec3> corners;
  const auto ballOf = [&](uint32_t first, uint32_t end) {
    corners.clear();
    for (uint32_t i = first; i < end; ++i)
      for (int k = 0; k < 3; ++k) corners.push_back(cornerOf(order[i], k));
    return enclosingBall(corners);
  };
  if (split) tree.balls[0] = ballOf(0, count);
  while (!pending.empty()) {
    const Range r = pending.back();
    pending.pop_back();
    tree.balls[r.node] = ballOf(r.first, r.end);
    if (r.node >= tree.leafBase) {
      std::copy(order.begin() + r.first, order.begin() + r.end,
                tree.leafTriangles.begin() + uint64_t(r.node - tree.leafBase) * leafSize);
      continue;
    }
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (uint32_t i = r.first; i < r.end; ++i) {
      lo = glm::min(lo, centroids[order[i]]);
      hi = glm::max(hi, centroids[order[i]]);
    }
    const glm::dvec3 extent = hi - lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    std::sort(order.begin() + r.first, order.begin() + r.end, [&](uint32_t a, uint32_t b) {
      return centroids[a][axis] < centroids[b][axis] || (centroids[a][axis] == centroids[b][axis] && a < b);
    });
    const uint32_t middle = r.first + (r.end - r.first) / 2;
    pending.push_back({2 * r.node + 1, r.first, middle});
    pending.push_back({2 * r.node + 2, middle, r.end});
  }
  return tree;
}

// The balls' float bits, a texel per node.
std::vector<glm::uvec4> ballTexels(const std::vector<glm::vec4>& balls) {
  std::vector<glm::uvec4> texels(balls.size());
  std::transform(balls.begin(), balls.end(), texels.begin(), [](const glm::vec4& b) { return glm::floatBitsToUint(b); });
  return texels;
}

// Per leaf slot the float bits of its triangle's corners, the first one's w the triangle's index
// (kNoTriangle in an unused slot).
std::vector<glm::uvec4> leafCorners(const Scene& scene, const std::vector<uint32_t>& leafTriangles) {
  std::vector<glm::uvec4> corners(3 * leafTriangles.size(), glm::uvec4(0u));
  for (size_t i = 0; i < leafTriangles.size(); ++i) {
    const uint32_t t = leafTriangles[i];
    if (t != kNoTriangle)
      for (int k = 0; k < 3; ++k)
        corners[3 * i + k] = glm::uvec4(glm::floatBitsToUint(scene.positions[scene.triangles[t][k]]), 0u);
    corners[3 * i].w = t;
  }
  return corners;
}

class MetricTreeMethod final : public ShadowMethod {
 public:
  explicit MetricTreeMethod(const MethodSetup& setup)
      : scene_(setup.scene), gbuffer_(setup.gbuffer), sides_(setup.context, setup.scene),
        counters_(setup.context, setup.options.workCounters,
                  {count::kMtsvSamples, count::kMtsvNodes, count::kMtsvTriangleTests},
                  {count::kMtsvNodes, count::kMtsvTriangleTests}) {
    const BallTree tree = buildBallTree(scene_.scene(), kLeafSize);
    constants_.leafSize = kLeafSize;
    balls_ = uploadTexelTable(setup.context, ballTexels(tree.balls), kBallImageWidth);
    leafCorners_ = uploadTexelTable(setup.context, leafCorners(scene_.scene(), tree.leafTriangles), kSlotImageWidth);
    constants_.leafBase = tree.leafBase;
    createPipeline(setup.context, gbuffer_.targets());
  }

  void record(const FrameInputs& frame) override {
    const vk::CommandBuffer cmd = frame.cmd;
    Constants constants = constants_;
    constants.light = lightConstants(scene_, frame.light, frame.worldLight);
    constants.maskLayer = frame.lightIndex;
    if (frame.lightIndex == 0) counters_.recordSlot(cmd, frame.slot);
    // The rounding grows with the largest coordinate of the sample, the centres and the light (in
    // double: a light far away makes it infinite, and nothing is skipped, rather than overflow).
    const glm::dvec3 l(frame.light);
    const double lightScale = frame.light.w != 0.0f ? glm::length(l / double(frame.light.w)) : glm::length(l);
    constants.margin = float(double(kMarginUlps) * std::numeric_limits<float>::epsilon() *
                             (double(scene_.coordinateScale()) + lightScale));
    sides_.record(cmd, constants.light);
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *bindings_.layout, 0, *bindings_.set, {});
    cmd.pushConstants<Constants>(*bindings_.layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
    const GBufferTargets& t = gbuffer_.targets();
    cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    frame.mark(stage::kTraversal);
    counters_.recordHostRead(cmd);
  }

  void addWorkCounts(uint32_t slot, std::map<std::string, double>& counts) const override {
    if (!counters_.counting()) return;
    counters_.addCounts(slot, counts);
    const double samples = double(counters_.sum(slot, 0));
    counts[count::kMtsvNodesPerSample] += samples > 0.0 ? double(counters_.sum(slot, 1)) / samples : 0.0;
    counts[count::kMtsvTriangleTestsPerSample] += samples > 0.0 ? double(counters_.sum(slot, 2)) / samples : 0.0;
  }

  uint64_t memoryBytes() const override {
    return sides_.memoryBytes() + balls_.bytes + leafCorners_.bytes + counters_.memoryBytes();
  }

 private:
  void createPipeline(const Context& context, const GBufferTargets& t) {
    bindings_ = computeBindings(context,
                                {*t.position.view, *t.triangle.view, *t.mask.view, &scene_.positions(),
                                 &scene_.triangles(), &sides_.sides(), *balls_.view, *leafCorners_.view,
                                 &counters_.buffer()},
                                sizeof(Constants));
    // Specialisation constant 0: kCountWork (mtsv_traverse.comp.glsl).
    const VkBool32 counting = counters_.counting() ? VK_TRUE : VK_FALSE;
    const vk::SpecializationMapEntry entry(0, 0, sizeof(VkBool32));
    const vk::SpecializationInfo specialization(1, &entry, sizeof(counting), &counting);
    pipeline_ = bindings_.pipeline(context, shader_mtsv_traverse_comp(), &specialization);
  }

  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  Constants constants_{};
  LightSides sides_;
  WorkCounters counters_;
  Image balls_;
  Image leafCorners_;
  ComputeBindings bindings_;
  SharedPipeline pipeline_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createMtsvMethod(const MethodSetup& setup) {
  return std::make_unique<MetricTreeMethod>(setup);
}

uint64_t mtsvMemoryEstimate(const WorkloadSize& size) {
  // A light side per triangle; the leaves padded to a power of two: at most two slots of three
  // corners per triangle and 4 * T / kLeafSize balls.
  return kSideBytes * size.triangles + texelImageBytes(3 * 2 * size.triangles, kSlotImageWidth) +
         texelImageBytes(4 * size.triangles / kLeafSize + 1, kBallImageWidth);
}

}  // namespace sombra::gpu

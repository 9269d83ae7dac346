#include "light_grids/light_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "shaders.hpp"
#include "triangle_image.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/glsl_subset.h"

namespace sombra::gpu {
namespace {

constexpr uint32_t kMinSize = 16;
constexpr uint32_t kMaxSize = 4096;
constexpr uint64_t kNodesPerTriangle = 8;
// glsl/light_grid_lists.glslh's nodes: a uvec2 (triangle, next) each.
constexpr uint64_t kNodeBytes = sizeof(glsl::uvec2);
constexpr uint64_t kFaces = 6;
// Lists hold the triangles within a quarter texel (texel coordinates span 2 / size per texel): a
// sample known to within an eighth of a texel finds every triangle that can shadow it in its list.
constexpr float kMarginInTexels = 0.25f;

// Per face a list of its large triangles after the texels' lists.
uint64_t lists(uint32_t size) { return kFaces * size * size + kFaces; }

}  // namespace

uint32_t checkedLightGridSize(uint32_t size, MethodOption option) {
  if (size < kMinSize || size > kMaxSize || (size & (size - 1)) != 0)
    throw OptionError(option, fmt::format("{} texels per face is not a power of two from {} to {}", size, kMinSize,
                                          kMaxSize));
  return size;
}

uint64_t LightGrid::nodesFor(uint64_t triangles, uint32_t size) {
  return kNodesPerTriangle * triangles + lists(size);
}

uint64_t LightGrid::bytesFor(uint64_t triangles, uint32_t size, uint64_t nodes) {
  return 4 * std::max<uint64_t>(triangles, 1) + ClosedPartRules::memoryEstimate(triangles) + 4 * lists(size) +
         kNodeBytes * nodes + 4 + (lists(size) + 31) / 32 * 4 + triangleImageBytes(triangles);
}

LightGrid::LightGrid(const Context& context, SceneResources& scene, uint32_t size, uint64_t nodes, MethodOption option,
                     bool closedParts)
    : context_(context), scene_(scene), size_(checkedLightGridSize(size, option)), sides_(context, scene),
      closedParts_(context, scene, closedParts) {
  const uint64_t range = context_.physicalDevice().getProperties().limits.maxStorageBufferRange;
  const uint64_t wanted = nodes > 0 ? nodes : nodesFor(scene_.triangleCount(), size_);
  capacity_ = uint32_t(std::min<uint64_t>({wanted, range / kNodeBytes, std::numeric_limits<uint32_t>::max() - 1}));
  using Usage = vk::BufferUsageFlagBits;
  const auto storage = Usage::eStorageBuffer | Usage::eTransferDst;
  heads_ = context_.createBuffer(4 * lists(size_), storage, Memory::DeviceLocal, "light grid heads");
  nodes_ = context_.createBuffer(kNodeBytes * capacity_, storage, Memory::DeviceLocal, "light grid nodes");
  control_ = context_.createBuffer(4, storage, Memory::DeviceLocal, "light grid control");
  overflowed_ = context_.createBuffer((lists(size_) + 31) / 32 * 4, storage, Memory::DeviceLocal,
                                      "light grid overflow bits");
  triangles_ = createTriangleImage(context_, scene_.triangleCount());
  const std::array<const Buffer*, 7> grid = buffers();
  bin_ = computeStage(context_, shader_light_grid_bin_comp(),
                      std::array{grid[0], grid[1], grid[2], grid[3], grid[4], grid[5], grid[6],
                                 &closedParts_.partOf(), &closedParts_.rules()},
                      sizeof(LightGridFrame));
  triangleBindings_ = computeBindings(context_,
                                      {&scene_.positions(), &scene_.triangles(), &sides_.sides(), *triangles_.view,
                                       &closedParts_.partOf(), &closedParts_.rules()},
                                      sizeof(LightGridFrame));
  trianglePipeline_ = triangleBindings_.pipeline(context_, shader_light_grid_triangles_comp());
}

std::array<const Buffer*, 7> LightGrid::buffers() const {
  return {&scene_.positions(), &scene_.triangles(), &sides_.sides(), &heads_, &nodes_, &control_, &overflowed_};
}

uint64_t LightGrid::memoryBytes() const {
  return sides_.memoryBytes() + closedParts_.memoryBytes() + heads_.size + nodes_.size + control_.size +
         overflowed_.size + triangles_.bytes;
}

LightGridFrame LightGrid::frame(const LightConstants& light, uint32_t maskLayer) const {
  LightGridFrame f = lightGridFrame(scene_, light, size_, maskLayer);
  f.capacity = capacity_;
  return f;
}

LightGridFrame lightGridFrame(const SceneResources& scene, const LightConstants& light, uint32_t size,
                              uint32_t maskLayer) {
  constexpr float eps = std::numeric_limits<float>::epsilon();
  const float scale = scene.coordinateScale();
  const glm::vec4& l = light.light;
  LightGridFrame f{};
  f.light = light;
  f.faces = 0x3fu;
  f.size = size;
  f.triangleCount = scene.triangleCount();
  f.maskLayer = maskLayer;
  f.margin = kMarginInTexels * 2.0f / float(size);
  // certainlyBeyond()'s rounding of light depths: 32 half-ulps of the scene's scale.
  const float depthRounding = 16.0f * eps * scale;
  const glm::dvec3 point = l.w != 0.0f ? glm::dvec3(glm::vec3(l)) / double(l.w) : glm::dvec3(0.0);
  const double distance = glm::length(point);
  const bool far = l.w != 0.0f && !(distance <= std::ldexp(double(std::max(scale, 1e-30f)), 40));
  if (l.w != 0.0f && !far) {
    const glm::vec3 position = glm::vec3(l) / l.w;
    const glm::vec3 m = glm::abs(position);
    f.origin = glm::vec4(position, 1.0f);
    f.faceCount = 6;
    // The float position is within an ulp of the exact light (its move into the local frame and
    // the division, half an ulp each), and x - L rounds by half an ulp of the larger operand.
    f.errorW = 1.01f * eps * (scale + 2.0f * std::max({m.x, m.y, m.z}));
    f.axisT.w = depthRounding;
    return f;
  }
  // The orthographic face: S, T orthonormal to the direction, over the bounding sphere (C, h).
  const glm::vec3 direction = glm::normalize(glm::vec3(l));
  const glm::vec3 helper = std::abs(direction.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 s = glm::normalize(glm::cross(direction, helper));
  const glm::vec3 t = glm::cross(direction, s);
  const Bounds& b = scene.bounds();
  const glm::vec3 centre = b.empty() ? glm::vec3(0.0f) : 0.5f * (b.min + b.max);
  const float radius = b.empty() ? 1.0f : std::max(0.5f * glm::length(b.max - b.min), scale * 1e-6f) * 1.0001f;
  f.origin = glm::vec4(centre, 1.0f);
  f.axisS = glm::vec4(s, 1.0f / radius);
  f.axisT = glm::vec4(t, depthRounding);
  f.faceCount = 1;
  // x - C, its dot products with S and T (|x - C| <= 2 scale) and the scaling, generously; for a
  // point light far away also how far its rays through the scene's cube (within sqrt(3) scale of
  // the frame's origin, over lengths up to 2 sqrt(3) scale) stray from the direction: 6 scale^2 /
  // (distance - 2 scale), over h.
  f.errorW = 8.0f * eps * scale / radius;
  if (far) f.errorW += float(8.0 * double(scale) * double(scale) / ((distance - 2.0 * double(scale)) * double(radius)));
  // S and T are orthogonal to the light's direction D only to rounding: along a ray's chord of the
  // sphere (at most 2 h long) w.x drifts by 2 h |D.S| times the float 1 / h, w.y by 2 h |D.T| times
  // it (in double from the exact D, with 0.5% of slack).
  const glm::dvec3 exact = glm::normalize(glm::dvec3(glm::vec3(l)));
  const double drift = std::max(std::abs(glm::dot(exact, glm::dvec3(s))), std::abs(glm::dot(exact, glm::dvec3(t))));
  f.errorW += float(2.01 * double(radius) * double(f.axisS.w) * drift);
  return f;
}

void LightGrid::record(vk::CommandBuffer cmd, const LightGridFrame& frame, const glm::vec4& worldLight) {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  sides_.record(cmd, frame.light);
  closedParts_.record(cmd, worldLight, Stage::eComputeShader);
  // The previous light's (or frame's) lookups are done with the image and the lists; every texel
  // the lookups read is written anew.
  imageBarrier(cmd, *triangles_.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eGeneral, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eComputeShader,
               Access::eShaderStorageWrite);
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *trianglePipeline_);
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *triangleBindings_.layout, 0, *triangleBindings_.set, {});
  cmd.pushConstants<LightGridFrame>(*triangleBindings_.layout, vk::ShaderStageFlagBits::eCompute, 0, frame);
  ComputeStage::dispatchRows(cmd, (frame.triangleCount + 63) / 64);
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageRead | Access::eShaderStorageWrite, Stage::eTransfer,
                Access::eTransferWrite);
  cmd.fillBuffer(*heads_.buffer, 0, VK_WHOLE_SIZE, 0xffffffffu);
  cmd.fillBuffer(*control_.buffer, 0, VK_WHOLE_SIZE, 0);
  cmd.fillBuffer(*overflowed_.buffer, 0, VK_WHOLE_SIZE, 0);
  memoryBarrier(cmd, Stage::eTransfer, Access::eTransferWrite, Stage::eComputeShader,
                Access::eShaderStorageRead | Access::eShaderStorageWrite);
  bin_.dispatch(cmd, frame, (frame.triangleCount + 63) / 64);
  // The image's writes and the lists' before the lookups.
  memoryBarrier(cmd, Stage::eComputeShader, Access::eShaderStorageWrite, Stage::eComputeShader,
                Access::eShaderStorageRead);
}

}  // namespace sombra::gpu

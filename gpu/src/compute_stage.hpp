#pragma once
// A compute pipeline over storage buffers: the form of every compute stage of the stencil methods.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "context.hpp"

namespace sombra::gpu {

struct ComputeStage {
  vk::raii::DescriptorSetLayout setLayout{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  vk::raii::PipelineLayout layout{nullptr};
  SharedPipeline pipeline{nullptr};

  // Binds the pipeline and its set, pushes `constants` and dispatches `groups` work groups,
  // split into rows (dispatchRows()); shaders index them with linear_invocation.glslh and skip
  // the invocations of the last row's excess groups.
  template <typename Constants>
  void dispatch(vk::CommandBuffer cmd, const Constants& constants, uint32_t groups) const {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, *set, {});
    cmd.pushConstants<Constants>(*layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
    dispatchRows(cmd, groups);
  }

  // dispatch() with the work group counts read from `buffer` at `offset` (a VkDispatchIndirectCommand).
  template <typename Constants>
  void dispatchIndirect(vk::CommandBuffer cmd, const Constants& constants, const Buffer& buffer,
                        vk::DeviceSize offset = 0) const {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, *set, {});
    cmd.pushConstants<Constants>(*layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
    cmd.dispatchIndirect(*buffer.buffer, offset);
  }

  // The least maxComputeWorkGroupCount every Vulkan device has, in x and y.
  static constexpr uint32_t kMaxGroupsPerRow = 65535;

  // Dispatches at least `groups` work groups as rows of at most kMaxGroupsPerRow, so that a
  // scene of any size stays within every device's limits: groups x 1 x 1 up to that, then
  // kMaxGroupsPerRow x ceil(groups / kMaxGroupsPerRow) x 1.
  static void dispatchRows(vk::CommandBuffer cmd, uint32_t groups) {
    if (groups == 0) return;
    const uint32_t x = std::min(groups, kMaxGroupsPerRow);
    cmd.dispatch(x, (groups + x - 1) / x, 1);
  }
};

// A storage image (bound in the general layout) or a storage buffer.
using StorageResource = std::variant<vk::ImageView, const Buffer*>;

// One descriptor set binding `resources` at bindings 0, 1, ... for the compute stage, and a pipeline
// layout of that set and `pushBytes` of push constants: what the compute passes that test view
// samples share. The resources must outlive it.
struct ComputeBindings {
  vk::raii::DescriptorSetLayout setLayout{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  vk::raii::PipelineLayout layout{nullptr};
  // The layout's definition (descriptor types, push constant bytes, stages) as bytes: equal keys,
  // identically defined layouts.
  std::string layoutKey;

  // The compute pipeline of `spirv` (entry point "main") over this layout; `specialization` may be
  // null. Shared with every earlier stage of the context that made it from the same shader,
  // constants and layout definition (Context::sharedComputePipeline()).
  SharedPipeline pipeline(const Context& context, const std::vector<uint32_t>& spirv,
                          const vk::SpecializationInfo* specialization = nullptr) const;
};

// `stages`: the shader stages that see the set and the push constants (ofts' rasterization path
// shares its compute passes' set).
ComputeBindings computeBindings(const Context& context, const std::vector<StorageResource>& resources,
                                uint32_t pushBytes, vk::ShaderStageFlags stages = vk::ShaderStageFlagBits::eCompute);
// computeBindings() without the set (pool and set stay null): the layouts of a set binding
// resources of `types` at 0, 1, ..., for pipelines made before their resources exist.
ComputeBindings computeLayout(const Context& context, const std::vector<vk::DescriptorType>& types,
                              uint32_t pushBytes, vk::ShaderStageFlags stages = vk::ShaderStageFlagBits::eCompute);

// A descriptor pool and its one set of `setLayout` (computeLayout's), binding `resources` at 0,
// 1, ...; the resources must outlive it.
struct StorageSet {
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
};
StorageSet storageSet(const Context& context, vk::DescriptorSetLayout setLayout,
                      const std::vector<StorageResource>& resources);

// A compute pipeline whose set 0 binds `buffers` as storage buffers 0, 1, ... and whose push
// constants are `pushBytes` long; the buffers must outlive the stage.
template <size_t N>
ComputeStage computeStage(const Context& context, const std::vector<uint32_t>& spirv,
                          const std::array<const Buffer*, N>& buffers, uint32_t pushBytes) {
  ComputeBindings bindings = computeBindings(context, std::vector<StorageResource>(buffers.begin(), buffers.end()), pushBytes);
  ComputeStage s;
  s.pipeline = bindings.pipeline(context, spirv);
  s.setLayout = std::move(bindings.setLayout);
  s.pool = std::move(bindings.pool);
  s.set = std::move(bindings.set);
  s.layout = std::move(bindings.layout);
  return s;
}

// computeStage() for buffers made later (before the first frame that dispatches it): the layouts
// and the pipeline of N storage buffers now, the set once bindBuffers() names them.
template <size_t N>
ComputeStage computeStageLayout(const Context& context, const std::vector<uint32_t>& spirv, uint32_t pushBytes,
                                const vk::SpecializationInfo* specialization = nullptr) {
  ComputeBindings bindings =
      computeLayout(context, std::vector<vk::DescriptorType>(N, vk::DescriptorType::eStorageBuffer), pushBytes);
  ComputeStage s;
  s.pipeline = bindings.pipeline(context, spirv, specialization);
  s.setLayout = std::move(bindings.setLayout);
  s.layout = std::move(bindings.layout);
  return s;
}

// Gives `stage` (computeStageLayout<N>'s) its set over `buffers`, which must outlive it. A set it
// had before is freed first, into its own pool, before that pool is replaced.
template <size_t N>
void bindBuffers(const Context& context, ComputeStage& stage, const std::array<const Buffer*, N>& buffers) {
  StorageSet s = storageSet(context, *stage.setLayout, std::vector<StorageResource>(buffers.begin(), buffers.end()));
  stage.set = std::move(s.set);
  stage.pool = std::move(s.pool);
}

// A device-local storage buffer (plus `extraUsage`) holding `values`; an empty table gets one
// unused element, as a zero-sized buffer is invalid. `what` names it in limit errors.
template <typename T>
Buffer uploadStorage(const Context& context, const std::vector<T>& values, vk::BufferUsageFlags extraUsage = {},
                     const char* what = "storage buffer") {
  const std::vector<T> padded = values.empty() ? std::vector<T>(1) : values;
  return context.uploadBuffer(padded.data(), padded.size() * sizeof(T),
                              vk::BufferUsageFlagBits::eStorageBuffer | extraUsage, what);
}

}  // namespace sombra::gpu

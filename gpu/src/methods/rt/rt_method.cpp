#include "methods/rt/rt_method.hpp"

#include <algorithm>
#include <array>

#include "compute_stage.hpp"
#include "shaders.hpp"
#include "light_sides.hpp"
#include "methods/rt/rt_constants.h"
#include "sombra/gpu/stages.hpp"

namespace sombra::gpu {
namespace {

struct AccelerationStructure {
  Buffer storage;
  vk::raii::AccelerationStructureKHR handle{nullptr};
};

class RtMethod final : public ShadowMethod {
 public:
  explicit RtMethod(const MethodSetup& setup)
      : context_(setup.context), scene_(setup.scene), gbuffer_(setup.gbuffer),
        rebuildEveryFrame_(setup.options.rt.rebuild == RtOptions::Rebuild::EveryFrame), sides_(setup.context, setup.scene) {
    constants_.size = {gbuffer_.targets().width, gbuffer_.targets().height};
    createAccelerationStructures();
    context_.submitAndWait([&](vk::CommandBuffer cmd) { recordBuild(cmd); });
    createPipeline();
  }

  void record(const FrameInputs& frame) override {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    const vk::CommandBuffer cmd = frame.cmd;
    // One build per frame serves all its lights.
    if (rebuildEveryFrame_ && frame.lightIndex == 0) {
      recordBuild(cmd);
      memoryBarrier(cmd, Stage::eAccelerationStructureBuildKHR, Access::eAccelerationStructureWriteKHR,
                    Stage::eComputeShader, Access::eAccelerationStructureReadKHR);
      frame.mark(stage::kAccelerationBuild);
    }
    glsl::RtConstants constants = constants_;
    constants.light = lightConstants(scene_, frame.light, frame.worldLight);
    constants.maskLayer = frame.lightIndex;
    sides_.record(cmd, constants.light);
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, *descriptorSet_, {});
    cmd.pushConstants<glsl::RtConstants>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, constants);
    cmd.dispatch((constants.size.x + 7) / 8, (constants.size.y + 7) / 8, 1);
    frame.mark(stage::kShadowRays);
  }

  // The structures keep their sizes (same triangles): the BLAS is refitted to the moved positions
  // (its boxes still hold every triangle, so the ray query reports the same candidates), built
  // again every kMovesPerRebuild-th move so that its boxes do not grow loose; the TLAS of its one
  // instance is built again. With rt-rebuild every-frame the next frame builds both anyway.
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    if (rebuildEveryFrame_) return true;
    const bool refit = ++moves_ % kMovesPerRebuild != 0;
    context_.submitAndWait([&](vk::CommandBuffer cmd) { recordBuild(cmd, refit); });
    return true;
  }

  uint64_t memoryBytes() const override {
    return blas_.storage.size + tlas_.storage.size + instances_.size + scratch_.size + sides_.memoryBytes();
  }

 private:
  void createAccelerationStructures() {
    const auto& device = context_.device();
    using Usage = vk::BufferUsageFlagBits;
    // No OPAQUE flag: the shader must see every candidate to skip the sample's own triangle.
    blasGeometry_ = vk::AccelerationStructureGeometryKHR(
        vk::GeometryTypeKHR::eTriangles,
        vk::AccelerationStructureGeometryTrianglesDataKHR(vk::Format::eR32G32B32Sfloat, scene_.positions().address,
                                                          sizeof(glm::vec3), maxVertex(), vk::IndexType::eUint32,
                                                          scene_.triangles().address));
    triangleCount_ = scene_.triangleCount();
    const auto blasSizes = sizes(vk::AccelerationStructureTypeKHR::eBottomLevel, blasGeometry_, triangleCount_);
    blas_ = create(vk::AccelerationStructureTypeKHR::eBottomLevel, blasSizes.accelerationStructureSize);

    vk::AccelerationStructureInstanceKHR instance;
    instance.transform.matrix = std::array<std::array<float, 4>, 3>{
        std::array<float, 4>{1, 0, 0, 0}, std::array<float, 4>{0, 1, 0, 0}, std::array<float, 4>{0, 0, 1, 0}};
    instance.mask = 0xff;
    instance.flags = VkGeometryInstanceFlagsKHR(vk::GeometryInstanceFlagBitsKHR::eTriangleFacingCullDisable);
    instance.accelerationStructureReference =
        device.getAccelerationStructureAddressKHR(vk::AccelerationStructureDeviceAddressInfoKHR(*blas_.handle));
    instances_ = context_.uploadBuffer(&instance, sizeof(instance),
                                       Usage::eShaderDeviceAddress | Usage::eAccelerationStructureBuildInputReadOnlyKHR);
    tlasGeometry_ = vk::AccelerationStructureGeometryKHR(
        vk::GeometryTypeKHR::eInstances, vk::AccelerationStructureGeometryInstancesDataKHR(false, instances_.address));
    const auto tlasSizes = sizes(vk::AccelerationStructureTypeKHR::eTopLevel, tlasGeometry_, 1);
    tlas_ = create(vk::AccelerationStructureTypeKHR::eTopLevel, tlasSizes.accelerationStructureSize);

    const auto alignment = context_.physicalDevice()
                               .getProperties2<vk::PhysicalDeviceProperties2,
                                               vk::PhysicalDeviceAccelerationStructurePropertiesKHR>()
                               .get<vk::PhysicalDeviceAccelerationStructurePropertiesKHR>()
                               .minAccelerationStructureScratchOffsetAlignment;
    scratchAlignment_ = std::max<vk::DeviceSize>(alignment, 1);
    const vk::DeviceSize scratch =
        std::max({blasSizes.buildScratchSize, blasSizes.updateScratchSize, tlasSizes.buildScratchSize}) +
        scratchAlignment_;
    scratch_ = context_.createBuffer(scratch, Usage::eStorageBuffer | Usage::eShaderDeviceAddress, Memory::DeviceLocal);
  }

  uint32_t maxVertex() const { return uint32_t(scene_.positions().size / sizeof(glm::vec3)) - 1; }

  vk::AccelerationStructureBuildSizesInfoKHR sizes(vk::AccelerationStructureTypeKHR type,
                                                   const vk::AccelerationStructureGeometryKHR& geometry,
                                                   uint32_t primitives) const {
    const vk::AccelerationStructureBuildGeometryInfoKHR info(type, buildFlags(type),
                                                             vk::BuildAccelerationStructureModeKHR::eBuild, {}, {},
                                                             geometry);
    return context_.device().getAccelerationStructureBuildSizesKHR(vk::AccelerationStructureBuildTypeKHR::eDevice, info,
                                                                   primitives);
  }

  AccelerationStructure create(vk::AccelerationStructureTypeKHR type, vk::DeviceSize size) const {
    AccelerationStructure as;
    as.storage = context_.createBuffer(
        size, vk::BufferUsageFlagBits::eAccelerationStructureStorageKHR | vk::BufferUsageFlagBits::eShaderDeviceAddress,
        Memory::DeviceLocal);
    as.handle = vk::raii::AccelerationStructureKHR(
        context_.device(), vk::AccelerationStructureCreateInfoKHR({}, *as.storage.buffer, 0, size, type));
    return as;
  }

  // The BLAS may be refitted (ALLOW_UPDATE); the TLAS of one instance is always built.
  static vk::BuildAccelerationStructureFlagsKHR buildFlags(vk::AccelerationStructureTypeKHR type) {
    using Flag = vk::BuildAccelerationStructureFlagBitsKHR;
    return type == vk::AccelerationStructureTypeKHR::eBottomLevel ? Flag::ePreferFastTrace | Flag::eAllowUpdate
                                                                  : vk::BuildAccelerationStructureFlagsKHR(Flag::ePreferFastTrace);
  }

  // Builds both structures, or with `refitBlas` updates the BLAS in place from the positions
  // (mode UPDATE, source and destination the same) and builds the TLAS.
  void recordBuild(vk::CommandBuffer cmd, bool refitBlas = false) const {
    const vk::DeviceAddress scratch = (scratch_.address + scratchAlignment_ - 1) / scratchAlignment_ * scratchAlignment_;
    const auto build = [&](vk::AccelerationStructureTypeKHR type, const AccelerationStructure& as,
                           const vk::AccelerationStructureGeometryKHR& geometry, uint32_t primitives, bool refit) {
      using Mode = vk::BuildAccelerationStructureModeKHR;
      const vk::AccelerationStructureBuildGeometryInfoKHR info(type, buildFlags(type), refit ? Mode::eUpdate : Mode::eBuild,
                                                               refit ? *as.handle : vk::AccelerationStructureKHR(),
                                                               *as.handle, geometry, {}, scratch);
      const vk::AccelerationStructureBuildRangeInfoKHR range(primitives, 0, 0, 0);
      cmd.buildAccelerationStructuresKHR(info, &range, *context_.device().getDispatcher());
    };
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    // The previous frame's ray queries are done before the structures are rebuilt.
    memoryBarrier(cmd, Stage::eComputeShader, Access::eAccelerationStructureReadKHR,
                  Stage::eAccelerationStructureBuildKHR,
                  Access::eAccelerationStructureWriteKHR | Access::eAccelerationStructureReadKHR);
    build(vk::AccelerationStructureTypeKHR::eBottomLevel, blas_, blasGeometry_, triangleCount_, refitBlas);
    // The TLAS build reads the BLAS and reuses the scratch buffer.
    memoryBarrier(cmd, Stage::eAccelerationStructureBuildKHR, Access::eAccelerationStructureWriteKHR,
                  Stage::eAccelerationStructureBuildKHR,
                  Access::eAccelerationStructureReadKHR | Access::eAccelerationStructureWriteKHR);
    build(vk::AccelerationStructureTypeKHR::eTopLevel, tlas_, tlasGeometry_, 1, false);
  }

  void createPipeline() {
    const auto& device = context_.device();
    const auto compute = vk::ShaderStageFlagBits::eCompute;
    const std::array bindings = {
        vk::DescriptorSetLayoutBinding(0, vk::DescriptorType::eAccelerationStructureKHR, 1, compute),
        vk::DescriptorSetLayoutBinding(1, vk::DescriptorType::eStorageImage, 1, compute),
        vk::DescriptorSetLayoutBinding(2, vk::DescriptorType::eStorageImage, 1, compute),
        vk::DescriptorSetLayoutBinding(3, vk::DescriptorType::eStorageImage, 1, compute),
        vk::DescriptorSetLayoutBinding(4, vk::DescriptorType::eStorageBuffer, 1, compute),
        vk::DescriptorSetLayoutBinding(5, vk::DescriptorType::eStorageBuffer, 1, compute),
        vk::DescriptorSetLayoutBinding(6, vk::DescriptorType::eStorageBuffer, 1, compute)};
    setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
    const std::array poolSizes = {vk::DescriptorPoolSize(vk::DescriptorType::eAccelerationStructureKHR, 1),
                                  vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, 3),
                                  vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 3)};
    pool_ = vk::raii::DescriptorPool(
        device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSizes));
    descriptorSet_ = std::move(vk::raii::DescriptorSets(device, vk::DescriptorSetAllocateInfo(*pool_, *setLayout_)).front());

    const auto& t = gbuffer_.targets();
    const vk::AccelerationStructureKHR tlas = *tlas_.handle;
    const vk::WriteDescriptorSetAccelerationStructureKHR tlasInfo(tlas);
    const vk::DescriptorImageInfo position({}, *t.position.view, vk::ImageLayout::eGeneral);
    const vk::DescriptorImageInfo triangle({}, *t.triangle.view, vk::ImageLayout::eGeneral);
    const vk::DescriptorImageInfo mask({}, *t.mask.view, vk::ImageLayout::eGeneral);
    const vk::DescriptorBufferInfo positions(*scene_.positions().buffer, 0, VK_WHOLE_SIZE);
    const vk::DescriptorBufferInfo triangles(*scene_.triangles().buffer, 0, VK_WHOLE_SIZE);
    const vk::DescriptorBufferInfo sides(*sides_.sides().buffer, 0, VK_WHOLE_SIZE);
    vk::WriteDescriptorSet tlasWrite(*descriptorSet_, 0, 0, 1, vk::DescriptorType::eAccelerationStructureKHR);
    tlasWrite.pNext = &tlasInfo;
    device.updateDescriptorSets(
        {tlasWrite, vk::WriteDescriptorSet(*descriptorSet_, 1, 0, vk::DescriptorType::eStorageImage, position),
         vk::WriteDescriptorSet(*descriptorSet_, 2, 0, vk::DescriptorType::eStorageImage, triangle),
         vk::WriteDescriptorSet(*descriptorSet_, 3, 0, vk::DescriptorType::eStorageImage, mask),
         vk::WriteDescriptorSet(*descriptorSet_, 4, 0, vk::DescriptorType::eStorageBuffer, {}, positions),
         vk::WriteDescriptorSet(*descriptorSet_, 5, 0, vk::DescriptorType::eStorageBuffer, {}, triangles),
         vk::WriteDescriptorSet(*descriptorSet_, 6, 0, vk::DescriptorType::eStorageBuffer, {}, sides)},
        {});

    const vk::PushConstantRange push(compute, 0, sizeof(glsl::RtConstants));
    const vk::DescriptorSetLayout setLayout = *setLayout_;
    layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayout, push));
    const vk::raii::ShaderModule shader = context_.shaderModule(shader_rt_shadow_comp());
    pipeline_ = context_.createPipeline(
        vk::ComputePipelineCreateInfo({}, vk::PipelineShaderStageCreateInfo({}, compute, *shader, "main"), *layout_));
  }

  const Context& context_;
  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  bool rebuildEveryFrame_;
  LightSides sides_;
  glsl::RtConstants constants_{};
  uint32_t triangleCount_ = 0;
  // positionsMoved() calls so far; every kMovesPerRebuild-th builds the BLAS instead of refitting.
  static constexpr uint32_t kMovesPerRebuild = 8;
  uint32_t moves_ = 0;
  vk::AccelerationStructureGeometryKHR blasGeometry_;
  vk::AccelerationStructureGeometryKHR tlasGeometry_;
  AccelerationStructure blas_;
  AccelerationStructure tlas_;
  Buffer instances_;
  Buffer scratch_;
  vk::DeviceSize scratchAlignment_ = 1;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet descriptorSet_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createRtMethod(const MethodSetup& setup) { return std::make_unique<RtMethod>(setup); }

}  // namespace sombra::gpu

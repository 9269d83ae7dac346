#include "methods/dpm/dpm_method.hpp"

#include <array>
#include <vector>

#include "compute_stage.hpp"
#include "light_grids/light_grid.hpp"
#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"
#include "work_counters/work_counters.hpp"

namespace sombra::gpu {
namespace {

class DpmMethod final : public ShadowMethod {
 public:
  explicit DpmMethod(const MethodSetup& setup)
      : context_(setup.context), scene_(setup.scene), gbuffer_(setup.gbuffer),
        grid_(setup.context, setup.scene, setup.options.lightGrid.dpmSize, setup.options.testHooks.lightGridNodes,
              MethodOption::DpmSize, setup.options.lightGrid.dpmClosedParts),
        counters_(setup.context, setup.options.workCounters,
                  {count::kDpmSamples, count::kDpmTriangleTests, count::kDpmListLength,
                   count::kDpmEveryTriangleSamples},
                  {count::kDpmTriangleTests, count::kDpmListLength}) {
    createPipeline();
  }

  void record(const FrameInputs& frame) override {
    const vk::CommandBuffer cmd = frame.cmd;
    const LightGridFrame constants =
        grid_.frame(lightConstants(scene_, frame.light, frame.worldLight), frame.lightIndex);
    grid_.record(cmd, constants, frame.worldLight);
    frame.mark(stage::kDpmBin);
    if (frame.lightIndex == 0) counters_.recordSlot(cmd, frame.slot);
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *bindings_.layout, 0, *bindings_.set, {});
    cmd.pushConstants<LightGridFrame>(*bindings_.layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
    const GBufferTargets& t = gbuffer_.targets();
    cmd.dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    frame.mark(stage::kDpmLookup);
    counters_.recordHostRead(cmd);
  }

  void addWorkCounts(uint32_t slot, std::map<std::string, double>& counts) const override {
    if (!counters_.counting()) return;
    counters_.addCounts(slot, counts);
    const double samples = double(counters_.sum(slot, 0));
    counts[count::kDpmTriangleTestsPerSample] += samples > 0.0 ? double(counters_.sum(slot, 1)) / samples : 0.0;
    counts[count::kDpmListLengthPerSample] += samples > 0.0 ? double(counters_.sum(slot, 2)) / samples : 0.0;
  }

  uint64_t memoryBytes() const override { return grid_.memoryBytes() + counters_.memoryBytes(); }

  // The grid is binned from the positions in every frame, and its constants follow the scene's
  // bounds and scale there too: only the closed parts' rules go (moved parts may intersect
  // themselves).
  bool updatesOnMove() const override { return true; }
  bool positionsMoved() override {
    grid_.positionsMoved();
    return true;
  }

 private:
  void createPipeline() {
    const std::array<const Buffer*, 7> buffers = grid_.buffers();
    const GBufferTargets& t = gbuffer_.targets();
    std::vector<StorageResource> resources(buffers.begin(), buffers.end());
    resources.insert(resources.end(),
                     {*t.position.view, *t.triangle.view, *t.mask.view, &counters_.buffer(), grid_.triangleImage()});
    bindings_ = computeBindings(context_, resources, sizeof(LightGridFrame));
    // Specialisation constant 0: kCountWork (dpm_shadow.comp.glsl).
    const VkBool32 counting = counters_.counting() ? VK_TRUE : VK_FALSE;
    const vk::SpecializationMapEntry entry(0, 0, sizeof(VkBool32));
    const vk::SpecializationInfo specialization(1, &entry, sizeof(counting), &counting);
    pipeline_ = bindings_.pipeline(context_, shader_dpm_shadow_comp(), &specialization);
  }

  const Context& context_;
  const SceneResources& scene_;
  const GBufferPass& gbuffer_;
  LightGrid grid_;
  WorkCounters counters_;
  ComputeBindings bindings_;
  SharedPipeline pipeline_{nullptr};
};

}  // namespace

std::unique_ptr<ShadowMethod> createDpmMethod(const MethodSetup& setup) { return std::make_unique<DpmMethod>(setup); }

uint64_t dpmMemoryEstimate(const WorkloadSize& size) {
  const uint32_t texels = LightGridOptions{}.dpmSize;
  return LightGrid::bytesFor(size.triangles, texels, LightGrid::nodesFor(size.triangles, texels));
}

}  // namespace sombra::gpu

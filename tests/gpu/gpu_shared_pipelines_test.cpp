// The context's shared compute pipelines (Context::sharedComputePipeline(), through
// ComputeBindings::pipeline()): the same shader, constants and layout definition get the pipeline
// made first, and a change of any of the three gets a pipeline of its own, which runs what it was
// made with. White-box: it includes gpu/src.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "compute_stage.hpp"
#include "context.hpp"

namespace sombra::gpu {

const std::vector<uint32_t>& shader_shared_pipeline_probe_comp();
const std::vector<uint32_t>& shader_exact_orientation_probe_comp();

namespace {

constexpr uint32_t kCount = 100;

Context& validatedContext() {
  setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
  std::filesystem::create_directories(std::getenv("XDG_RUNTIME_DIR"));
  static Context context(DeviceOptions{"", true, {}});
  return context;
}

// The probe's layout over two storage buffers (and `extra` more), 4 bytes of push constants.
ComputeBindings probeLayout(const Context& context, uint32_t extra = 0) {
  return computeLayout(context, std::vector<vk::DescriptorType>(2 + extra, vk::DescriptorType::eStorageBuffer),
                       sizeof(uint32_t));
}

SharedPipeline probePipeline(const Context& context, const ComputeBindings& layout, uint32_t word,
                             const std::vector<uint32_t>& spirv = shader_shared_pipeline_probe_comp()) {
  const vk::SpecializationMapEntry entry(0, 0, sizeof(uint32_t));
  const vk::SpecializationInfo specialization(1, &entry, sizeof word, &word);
  return layout.pipeline(context, spirv, &specialization);
}

// What `pipeline` writes into the first kCount words, dispatched over a set of `layout`'s made
// afresh.
std::vector<uint32_t> run(const Context& context, const ComputeBindings& layout, const SharedPipeline& pipeline) {
  using Usage = vk::BufferUsageFlagBits;
  const Buffer words = context.createBuffer(kCount * sizeof(uint32_t), Usage::eStorageBuffer, Memory::HostVisible,
                                            "probe words");
  const Buffer unused = context.createBuffer(kCount * sizeof(uint32_t), Usage::eStorageBuffer, Memory::HostVisible,
                                             "probe input");
  std::memset(words.mapped, 0, kCount * sizeof(uint32_t));
  const StorageSet set = storageSet(context, *layout.setLayout, {&words, &unused});
  context.submitAndWait([&](vk::CommandBuffer cmd) {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout.layout, 0, *set.set, {});
    cmd.pushConstants<uint32_t>(*layout.layout, vk::ShaderStageFlagBits::eCompute, 0, kCount);
    cmd.dispatch((kCount + 63) / 64, 1, 1);
  });
  std::vector<uint32_t> out(kCount);
  std::memcpy(out.data(), words.mapped, out.size() * sizeof(uint32_t));
  return out;
}

TEST(SharedPipelines, TheSameShaderConstantsAndLayoutShareOnePipeline) {
  const Context& context = validatedContext();
  const uint64_t made = context.pipelinesCreated(), shared = context.pipelinesShared();
  const SharedPipeline first = [&] {
    // The layout it was made with is gone before it is used again (maintenance4).
    const ComputeBindings layout = probeLayout(context);
    return probePipeline(context, layout, 7);
  }();
  const ComputeBindings layout = probeLayout(context);
  const SharedPipeline again = probePipeline(context, layout, 7);
  EXPECT_EQ(*again, *first);
  EXPECT_EQ(context.pipelinesCreated() - made, 1u);
  EXPECT_EQ(context.pipelinesShared() - shared, 1u);
  EXPECT_EQ(run(context, layout, again), std::vector<uint32_t>(kCount, 7u));
  EXPECT_EQ(context.validationErrors(), 0u) << (context.validationMessages().empty() ? "" : context.validationMessages()[0]);
}

TEST(SharedPipelines, OtherConstantsShaderOrLayoutGetPipelinesOfTheirOwn) {
  const Context& context = validatedContext();
  const ComputeBindings layout = probeLayout(context);
  const SharedPipeline seven = probePipeline(context, layout, 7);
  const SharedPipeline nine = probePipeline(context, layout, 9);
  EXPECT_NE(*nine, *seven);
  EXPECT_EQ(run(context, layout, seven), std::vector<uint32_t>(kCount, 7u));
  EXPECT_EQ(run(context, layout, nine), std::vector<uint32_t>(kCount, 9u));

  // Another shader over an identically defined layout, with the same constants.
  const SharedPipeline other = probePipeline(context, layout, 7, shader_exact_orientation_probe_comp());
  EXPECT_NE(*other, *seven);

  // The same shader and constants over a layout of three buffers.
  const ComputeBindings wider = probeLayout(context, 1);
  EXPECT_NE(*probePipeline(context, wider, 7), *seven);
  EXPECT_EQ(context.validationErrors(), 0u) << (context.validationMessages().empty() ? "" : context.validationMessages()[0]);
}

}  // namespace
}  // namespace sombra::gpu

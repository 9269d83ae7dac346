// More overlapping shadow volumes than an 8-bit stencil holds: on stack:256 every stencil method
// (z-fail and z-pass) matches the reference with the automatic counter, reads the ground under
// the stack as lit when forced onto the stencil (the wrap this guards against), and the float
// counter gives the stencil's mask bit for bit where the stencil does not wrap.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/shadow_volume/overlap_bound.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 96;

std::vector<std::string> stencilVariants() {
  std::vector<std::string> variants;
  for (const std::string& v : test::methodVariants())
    if (gpu::findMethod(v.substr(0, v.find('+'))).stencil()) variants.push_back(v);
  return variants;
}

gpu::MethodOptions withCounter(const std::string& variant, const std::string& counter) {
  const std::string method = variant.substr(0, variant.find('+'));
  gpu::MethodOptions options = test::singleFrame(method, variant != method);
  gpu::setOptionValue(options, gpu::MethodOption::VolumeCounter, counter);
  return options;
}

class GpuVolumeCounter : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuVolumeCounter, StackedOccludersBeyondTheStencil) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = makeProceduralScene("stack:256");
  ASSERT_GT(volumeOverlapBound(scene.positions, scene.triangles, scene.light), 255u);
  const ExactReferee referee(scene);
  const auto compare = [&](const std::string& counter) {
    const gpu::Rendering r = renderer.render(scene, kSize, kSize, withCounter(GetParam(), counter));
    return compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
  };
  const ReferenceComparison automatic = compare("auto");
  EXPECT_TRUE(automatic.elsewhere.empty()) << automatic.elsewhere.size() << " pixels wrong away from a boundary";
  EXPECT_GT(automatic.mask.pixels - automatic.mask.differing, 0u);
  const ReferenceComparison stencil = compare("stencil");
  std::printf("%s: auto %llu differing, stencil alone %llu (%llu missing shadow)\n", GetParam().c_str(),
              (unsigned long long)automatic.mask.differing, (unsigned long long)stencil.mask.differing,
              (unsigned long long)stencil.mask.missingShadow);
  EXPECT_GT(stencil.elsewhere.size(), 100u) << "the 8-bit stencil should read 256 volumes as none";
  test::expectNoValidationErrors(renderer);
}

TEST_P(GpuVolumeCounter, FloatCounterEqualsStencil) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"default", "cube-edge"}) {
    SCOPED_TRACE(spec);
    const Scene scene = makeProceduralScene(spec);
    const gpu::Rendering stencil = renderer.render(scene, kSize, kSize, withCounter(GetParam(), "stencil"));
    const gpu::Rendering counted = renderer.render(scene, kSize, kSize, withCounter(GetParam(), "float"));
    uint64_t differing = 0, shadowed = 0;
    for (size_t i = 0; i < stencil.masks.front().size(); ++i) {
      differing += stencil.masks.front()[i] != counted.masks.front()[i];
      shadowed += stencil.masks.front()[i] == 0;
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(shadowed, 0u);
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuVolumeCounter, ::testing::ValuesIn(stencilVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra

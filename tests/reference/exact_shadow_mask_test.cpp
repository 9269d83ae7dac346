// rt-cpu's mask (reference/exact_shadow_mask.hpp): Embree's shadow rays with the pixels whose bit a
// tolerance decided re-decided by the exact referee, so that it is the referee's mask wherever
// the referee judges it; and rays towards lights Embree could not take as they were (far away,
// tiny w, huge directions) no longer abort.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reference/hand_scenes.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_shadow_mask.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 160;
constexpr uint32_t kHeight = 120;

struct Judged {
  ExactShadowMask rtCpu;
  ReferenceComparison comparison;
};

Judged judge(const Scene& scene, const glm::vec4& light) {
  const EmbreeScene embree(scene);
  const ExactReferee referee(scene);
  const GBuffer g = traceGBuffer(embree, scene, scene.camera, kWidth, kHeight);
  Judged j;
  j.rtCpu = exactShadowMask(embree, referee, scene.camera, g, light);
  j.comparison = compareWithReference(referee, scene.camera, light, g, j.rtCpu.mask);
  return j;
}

// Issue 26's face beside a perpendicular neighbour (exact_referee_test.cpp): the tracer shadows
// some top-face pixels that are exactly lit; those are in doubt and the referee lights them.
TEST(ExactShadowMask, FaceBesidePerpendicularNeighbourIsTheReferees) {
  const Scene scene = loadScene("box");
  const Judged j = judge(scene, glm::vec4(-4.0f, 2.000002f, 0.3f, 1.0f));
  std::printf("%llu re-decided, %llu differ from the referee\n", (unsigned long long)j.rtCpu.redecided,
              (unsigned long long)j.comparison.mask.differing);
  EXPECT_GT(j.rtCpu.redecided, 0u);
  EXPECT_EQ(j.comparison.mask.differing, 0u);
}

TEST(ExactShadowMask, EqualsTheRefereeAwayFromBoundaries) {
  struct Case {
    std::string name;
    Scene scene;
    glm::vec4 light;
  };
  std::vector<Case> cases;
  const auto add = [&](const std::string& name, Scene scene, const glm::vec4& light) {
    cases.push_back({name, std::move(scene), light});
  };
  const Scene box = loadScene("box");
  add("default", loadScene("default"), loadScene("default").light);
  add("spheres", loadScene("spheres:3x3:segments=16"), loadScene("spheres:3x3:segments=16").light);
  add("box, light on a top edge", box, {0.0f, 2.0f, 1.0f, 1.0f});
  add("box, light 1e-6 above the top face's plane", box, {0.25f, 2.000002f, 0.5f, 1.0f});
  add("cube-edge", loadScene("cube-edge"), loadScene("cube-edge").light);
  // Lights Embree aborted on (ray.valid()): components beyond ~1.8e18 once offset or divided by w.
  add("point light at 1e30", test::groundAndOccluder({1e30f, 1e30f, 1e30f, 1.0f}), {1e30f, 1e30f, 1e30f, 1.0f});
  add("w = 1e-30", test::groundAndOccluder({0.5f, 6.0f, 0.25f, 1e-30f}), {0.5f, 6.0f, 0.25f, 1e-30f});
  add("directional 1e38", test::groundAndOccluder({2e37f, 1e38f, 1e37f, 0.0f}), {2e37f, 1e38f, 1e37f, 0.0f});
  // (2, 10, 0) with w the smallest normal float.
  const glm::vec4 tiny(0x1p-125f, 10.0f * 0x1p-126f, 0.0f, 0x1p-126f);
  add("w = smallest normal", test::groundAndOccluder(tiny), tiny);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Judged j = judge(c.scene, c.light);
    uint64_t shadowed = 0;
    for (size_t i = 0; i < j.rtCpu.mask.size(); ++i) shadowed += j.comparison.compared[i] && j.rtCpu.mask[i] == 0;
    std::printf("%s: %llu compared, %llu shadowed, %llu re-decided, %llu differ (%llu next to a boundary)\n",
                c.name.c_str(), (unsigned long long)j.comparison.comparedPixels, (unsigned long long)shadowed,
                (unsigned long long)j.rtCpu.redecided, (unsigned long long)j.comparison.mask.differing,
                (unsigned long long)j.comparison.mask.differingNearBoundary);
    EXPECT_GT(j.comparison.comparedPixels, 0u);
    EXPECT_GT(shadowed, 0u);
    EXPECT_TRUE(j.comparison.elsewhere.empty());
  }
}

}  // namespace
}  // namespace sombra

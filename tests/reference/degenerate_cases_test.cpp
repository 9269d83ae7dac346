// The near-degenerate cases of support/degenerate_cases.hpp on the procedural test scenes: rt-cpu
// (exact_shadow_mask.hpp) equals the exact referee away from boundaries in every one of them; the
// referee agrees with the brute-force construction of its definition on sampled pixels; and exact
// translations change none of its bits.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_shadow_mask.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"
#include "support/brute_force_referee.hpp"
#include "support/degenerate_cases.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 160;
constexpr uint32_t kHeight = 120;
// Lights are picked on a finer view, where enough samples face each of them.
constexpr uint32_t kPickWidth = 160;
constexpr uint32_t kPickHeight = 120;

const std::vector<std::string>& sceneSpecs() {
  static const std::vector<std::string> specs = {"box", "cube-edge", "default"};
  return specs;
}

// Every degenerate view of `spec`.
std::vector<test::DegenerateView> views(const std::string& spec) {
  const Scene scene = loadScene(spec);
  const GBuffer pick = traceGBuffer(EmbreeScene(scene), scene, scene.camera, kPickWidth, kPickHeight);
  std::vector<test::DegenerateView> all = {test::grazingPointLights(scene, pick),
                                           test::grazingDirectionalLights(scene, pick)};
  for (test::DegenerateView& v : test::lightsBeyondSteepEdges(scene, pick, 4)) all.push_back(std::move(v));
  for (test::DegenerateView& v : test::camerasOnVolumeSides(scene)) all.push_back(std::move(v));
  const Scene base = test::quantized(scene);
  std::vector<glm::vec4> fewBits;
  for (const test::GeometryLight& g :
       test::lightsOnGeometry(base, traceGBuffer(EmbreeScene(base), base, base.camera, kPickWidth, kPickHeight)))
    if (g.where != "in a face") fewBits.push_back(g.light);
  for (test::DegenerateView& v : test::exactTranslations(base, fewBits)) all.push_back(std::move(v));
  return all;
}

TEST(DegenerateCases, RtCpuIsTheRefereesMaskAwayFromBoundaries) {
  std::vector<test::DegenerateView> all;
  for (const std::string& spec : sceneSpecs())
    for (test::DegenerateView& v : views(spec)) all.push_back(std::move(v));
  all.push_back(test::cameraInsideManyVolumes());
  uint64_t judged = 0, redecided = 0;
  for (const test::DegenerateView& view : all) {
    const EmbreeScene embree(view.scene);
    const ExactReferee referee(view.scene);
    const GBuffer g = traceGBuffer(embree, view.scene, view.scene.camera, kWidth, kHeight);
    for (size_t l = 0; l < view.lights.size(); ++l) {
      SCOPED_TRACE(view.name + ", " + view.lightNames[l]);
      const ExactShadowMask rtCpu = exactShadowMask(embree, referee, view.scene.camera, g, view.lights[l]);
      const ReferenceComparison c = compareWithReference(referee, view.scene.camera, view.lights[l], g, rtCpu.mask);
      EXPECT_TRUE(c.elsewhere.empty()) << c.elsewhere.size() << " pixels wrong, the first "
                                       << (c.elsewhere.empty() ? 0 : c.elsewhere[0] % kWidth) << ", "
                                       << (c.elsewhere.empty() ? 0 : c.elsewhere[0] / kWidth);
      judged += c.comparedPixels;
      redecided += rtCpu.redecided;
    }
  }
  std::printf("%zu views, %llu compared pixels, %llu re-decided\n", all.size(), (unsigned long long)judged,
              (unsigned long long)redecided);
  EXPECT_GT(judged, 50000u);
}

// Two shadowed and two lit compared pixels (by the referee) of every light of every view, where
// there are such, and one pixel the referee does not compare: a few hundred in all.
TEST(DegenerateCases, RefereeAgreesWithBruteForce) {
  uint64_t checked = 0, shadowed = 0;
  for (const std::string& spec : sceneSpecs()) {
    for (const test::DegenerateView& view : views(spec)) {
      const GBuffer g = traceGBuffer(EmbreeScene(view.scene), view.scene, view.scene.camera, kWidth, kHeight);
      const ExactReferee referee(view.scene);
      const PinholeRays rays(view.scene.camera, kWidth, kHeight);
      for (size_t l = 0; l < view.lights.size(); ++l) {
        SCOPED_TRACE(view.name + ", " + view.lightNames[l]);
        const RefereeMasks m = referee.decideImage(view.scene.camera, kWidth, kHeight, view.lights[l], g.triangle);
        int wanted[3] = {2, 2, 1};  // shadowed, lit, not compared
        const size_t start = (l * 7919 + checked * 104729) % g.triangle.size();
        for (size_t step = 0; step < g.triangle.size(); ++step) {
          const uint32_t i = uint32_t((start + step * 7) % g.triangle.size());
          if (g.triangle[i] == GBuffer::kNoHit) continue;
          int& want = wanted[m.compared[i] ? m.mask[i] : 2];
          if (want == 0) continue;
          --want;
          const test::BruteForceVerdict v = test::bruteForceVerdict(
              view.scene, view.scene.camera.position, rays.direction(float(i % kWidth) + 0.5f, float(i / kWidth) + 0.5f),
              g.triangle[i], view.lights[l]);
          EXPECT_EQ(m.mask[i], v.lit ? 1 : 0) << "pixel " << i % kWidth << ", " << i / kWidth;
          EXPECT_EQ(m.compared[i], v.compared ? 1 : 0) << "pixel " << i % kWidth << ", " << i / kWidth;
          ++checked;
          shadowed += !v.lit;
        }
      }
    }
  }
  std::printf("%llu pixels checked, %llu in shadow\n", (unsigned long long)checked, (unsigned long long)shadowed);
  EXPECT_GT(checked, 300u);
  EXPECT_GT(shadowed, 100u);
}

TEST(DegenerateCases, ExactTranslationsChangeNoBitOfTheReferee) {
  for (const std::string& spec : sceneSpecs()) {
    const Scene base = test::quantized(loadScene(spec));
    const std::vector<uint32_t> triangles =
        traceGBuffer(EmbreeScene(base), base, base.camera, kWidth, kHeight).triangle;
    std::vector<glm::vec4> fewBits;
    for (const test::GeometryLight& g :
         test::lightsOnGeometry(base, traceGBuffer(EmbreeScene(base), base, base.camera, kPickWidth, kPickHeight)))
      if (g.where != "in a face") fewBits.push_back(g.light);
    ASSERT_FALSE(fewBits.empty()) << spec;
    const ExactReferee here(base);
    for (const test::DegenerateView& view : test::exactTranslations(base, fewBits)) {
      const ExactReferee there(view.scene);
      for (size_t l = 0; l < view.lights.size(); ++l) {
        SCOPED_TRACE(view.name + ", light " + std::to_string(l));
        const glm::vec4 original = l == 0 ? base.light : fewBits[l - 1];
        const RefereeMasks a = here.decideImage(base.camera, kWidth, kHeight, original, triangles);
        const RefereeMasks b = there.decideImage(view.scene.camera, kWidth, kHeight, view.lights[l], triangles);
        EXPECT_EQ(a.mask, b.mask);
        EXPECT_EQ(a.compared, b.compared);
      }
    }
  }
}

}  // namespace
}  // namespace sombra

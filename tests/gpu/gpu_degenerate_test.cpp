// Every precise GPU method against the exact referee on the near-degenerate cases of
// support/degenerate_cases.hpp, for the procedural test scenes at 64x48: lights grazing face planes
// (point lights on and beside faces, edges and vertices, lights beyond steep edges, directional
// lights), cameras on and beside shadow-volume sides, a camera inside 256 volumes, exact
// translations. No pixel may be wrong away from a shadow boundary.
//
// Cases that a method still fails are listed in knownFailures() by method and the start of their
// names, each with the reason. A method's test is skipped (not passed), naming every failing case,
// when all its failures are listed and each of its entries still covers a failing case; it fails
// when an entry covers none (remove it) or an unlisted case fails. The list is to be emptied.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"
#include "support/degenerate_cases.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;
// Lights are picked on a finer view, where enough samples face each of them.
constexpr uint32_t kPickWidth = 160;
constexpr uint32_t kPickHeight = 120;

// A case is one light of one view: "<view name>, <light name>".
struct KnownFailure {
  std::vector<std::string> variants;  // as test::methodVariants() names them
  std::string cases;                  // the start of the names of the cases it covers
  const char* reason;
};

// What still fails, and why. Each entry must still fail in at least one of its cases, or the test
// fails until it is removed.
const std::vector<KnownFailure>& knownFailures() {
  static const std::vector<KnownFailure> known = {};
  return known;
}

struct View {
  test::DegenerateView view;
  bool small = false;  // of the small scenes, which every variant renders
};

// Every case of one scene: its lights in one view (one render, a mask per light), its cameras and
// its translations in views of their own.
std::vector<View> viewsOf(const std::string& spec, bool small) {
  const Scene scene = loadScene(spec);
  const GBuffer pick = traceGBuffer(EmbreeScene(scene), scene, scene.camera, kPickWidth, kPickHeight);
  test::DegenerateView lights = test::grazingPointLights(scene, pick);
  lights.name = scene.name + ": lights grazing face planes";
  for (std::string& name : lights.lightNames) name = "point light " + name;
  const auto merge = [&](const test::DegenerateView& v) {
    for (size_t i = 0; i < v.lights.size(); ++i) lights.add(v.name + ", " + v.lightNames[i], v.lights[i]);
  };
  merge(test::grazingDirectionalLights(scene, pick));
  for (const test::DegenerateView& v : test::lightsBeyondSteepEdges(scene, pick, 4)) merge(v);
  std::vector<View> views = {{lights, small}};
  for (const test::DegenerateView& v : test::camerasOnVolumeSides(scene)) views.push_back({v, small});
  const Scene base = test::quantized(scene);
  std::vector<glm::vec4> fewBits;
  for (const test::GeometryLight& g :
       test::lightsOnGeometry(base, traceGBuffer(EmbreeScene(base), base, base.camera, kPickWidth, kPickHeight)))
    if (g.where != "in a face") fewBits.push_back(g.light);
  for (const test::DegenerateView& v : test::exactTranslations(base, fewBits))
    views.push_back({v, small});
  return views;
}

const std::vector<View>& allViews() {
  static const std::vector<View> views = [] {
    std::vector<View> all;
    for (const char* spec : {"box", "cube-edge", "default"})
      for (View& v : viewsOf(spec, std::string(spec) != "default")) all.push_back(std::move(v));
    all.push_back({test::cameraInsideManyVolumes(), false});
    return all;
  }();
  return views;
}

class GpuDegenerate : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuDegenerate, MatchesTheRefereeAwayFromBoundaries) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const gpu::MethodOptions options = test::singleFrame(method, GetParam() != method);
  // The per-triangle volumes are slow on a software device (12 s and 80 s for every case on
  // lavapipe): the small scenes only.
  const bool smallOnly = method.rfind("tssv-triangle-", 0) == 0;
  std::map<std::string, std::string> failed;  // case -> what failed
  uint64_t compared = 0;
  uint32_t refused = 0;  // views forced z-pass refused
  for (const View& v : allViews()) {
    if (smallOnly && !v.small) continue;
    const test::DegenerateView& view = v.view;
    gpu::Rendering r;
    try {
      r = renderer.render(view.scene, kWidth, kHeight, options, {view.scene.camera, view.lights});
    } catch (const InputError&) {
      // Forced z-pass refuses a view where a volume side may pass nearer the camera than the near
      // plane (docs/EXACTNESS.md); --counting auto counts that view with z-fail, checked instead.
      if (options.stencil.counting != gpu::StencilOptions::Counting::ZPass) throw;
      gpu::MethodOptions automatic = options;
      automatic.stencil.counting = gpu::StencilOptions::Counting::Auto;
      r = renderer.render(view.scene, kWidth, kHeight, automatic, {view.scene.camera, view.lights});
      ++refused;
    }
    const ExactReferee referee(view.scene);
    for (size_t l = 0; l < view.lights.size(); ++l) {
      const ReferenceComparison c = compareWithReference(referee, view.scene.camera, view.lights[l], r.gbuffer, r.masks[l]);
      compared += c.comparedPixels;
      if (c.elsewhere.empty()) continue;
      failed[view.name + ", " + view.lightNames[l]] = std::to_string(c.elsewhere.size()) +
                                                      " pixels wrong away from boundaries, the first " +
                                                      std::to_string(c.elsewhere[0] % kWidth) + ", " +
                                                      std::to_string(c.elsewhere[0] / kWidth);
    }
  }
  EXPECT_GT(compared, smallOnly ? 20000u : 50000u);
  if (refused > 0) std::printf("%s: %u views refused by forced z-pass, checked under auto\n", GetParam().c_str(), refused);
  test::expectNoValidationErrors(renderer);
  std::string skipped;
  for (const KnownFailure& k : knownFailures()) {
    if (std::find(k.variants.begin(), k.variants.end(), GetParam()) == k.variants.end()) continue;
    size_t covered = 0;
    for (auto it = failed.begin(); it != failed.end();) {
      if (it->first.rfind(k.cases, 0) != 0) {
        ++it;
        continue;
      }
      skipped += "  " + it->first + ": " + it->second + " (" + k.reason + ")\n";
      it = failed.erase(it);
      ++covered;
    }
    if (covered == 0) ADD_FAILURE() << "listed as failing but passes (remove it from knownFailures()): " << k.cases;
  }
  for (const auto& [name, what] : failed) ADD_FAILURE() << name << ": " << what;
  if (!skipped.empty() && !HasFailure()) GTEST_SKIP() << "known failures, still failing:\n" << skipped;
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuDegenerate, ::testing::ValuesIn(test::methodVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra

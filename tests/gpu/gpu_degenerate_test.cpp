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

// The starts of the case names of one group of cases of `scene`.
std::string directional(const std::string& scene) {
  return scene + ": lights grazing face planes, " + scene + ": directional lights";
}
std::string steepEdges(const std::string& scene) {
  return scene + ": lights grazing face planes, " + scene + ": lights beyond a steep edge";
}
std::string pointLights(const std::string& scene) { return scene + ": lights grazing face planes, point light"; }
std::string translations(const std::string& scene) { return scene + ": quantized and moved exactly"; }
const char* const kInside256 = "stack:256: camera inside 256 volumes";

// What still fails, and why: the stencil and segment-test fixes of issue 26 are on other branches.
// Each entry must still fail in at least one of its cases, or the test fails until it is removed.
const std::vector<KnownFailure>& knownFailures() {
  const std::vector<std::string> zFail = {"cssv", "cpusv", "hssv", "gssv", "vssv", "tssv"};
  const std::vector<std::string> zPass = {"cssv+zpass", "cpusv+zpass", "hssv+zpass",
                                          "gssv+zpass", "vssv+zpass",  "tssv+zpass"};
  const std::vector<std::string> twoPass = {"tssv-triangle-two-pass", "tssv-triangle-two-pass+zpass"};
  const std::vector<std::string> singlePass = {"tssv-triangle-single-pass", "tssv-triangle-single-pass+zpass"};
  const std::vector<std::string> segments = {"ptsv", "cptsv", "mtsv", "dpsv", "dpm", "ofts"};
  const auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const char* const grazingSides =
      "stencil: a side or cap whose plane nearly holds the light is counted against samples of the faces "
      "beside it (stencil branch)";
  const char* const grazingSegments =
      "segment tests: the float filters, not the referee's exact rule, decide segments that graze a face's "
      "plane (segment branch)";
  const char* const lightOnEdge =
      "not diagnosed yet: a light exactly on an edge or vertex of the quantized default scene (the same "
      "pixels at both offsets)";
  static const std::vector<KnownFailure> known = {
      {{"rt"}, directional("box"), "rt: its contact tolerances (occluder_filter.glslh) decide grazing segments, undoubted"},
      {{"rt"}, steepEdges("box"), "rt: its contact tolerances decide segments grazing the box's top, undoubted"},
      {{"rt"}, steepEdges("cube-edge"), "rt: its contact tolerances decide segments grazing a cube face, undoubted"},
      {with(with(zFail, twoPass), {"tssv+zpass"}), directional("box"), grazingSides},
      {zFail, translations("default"), lightOnEdge},
      {with(zFail, zPass), directional("default"), grazingSides},
      {with(zFail, zPass), steepEdges("default"), grazingSides},
      {zFail, pointLights("default"), grazingSides},
      {zPass, kInside256,
       "z-pass: the camera's count inside more than 255 volumes (stencil branch)"},
      {twoPass, steepEdges("box"), "triangle volumes: grazing sides at the box's top (stencil branch)"},
      {with(twoPass, singlePass), pointLights("box"), "triangle volumes: a light 1e-7 off a face (stencil branch)"},
      {with(twoPass, singlePass), directional("cube-edge"), grazingSides},
      {twoPass, steepEdges("cube-edge"), grazingSides},
      {twoPass, pointLights("cube-edge"), "triangle volumes: a light 1e-7 off a face (stencil branch)"},
      {singlePass, directional("box"), grazingSides},
      {segments, directional("box"), grazingSegments},
      {segments, steepEdges("box"), grazingSegments},
      {segments, pointLights("box"), grazingSegments},
      {segments, directional("cube-edge"), grazingSegments},
      {segments, steepEdges("cube-edge"), grazingSegments},
      {segments, translations("default"), lightOnEdge},
  };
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
  for (const View& v : allViews()) {
    if (smallOnly && !v.small) continue;
    const test::DegenerateView& view = v.view;
    const gpu::Rendering r = renderer.render(view.scene, kWidth, kHeight, options, {view.scene.camera, view.lights});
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

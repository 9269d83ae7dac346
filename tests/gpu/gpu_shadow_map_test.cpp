// Shadow maps (sm, cube, dpsm) against the exact reference: culling never changes the mask, a
// face that EFC keeps is needed, the cube map's error on an analytic shadow stays within its
// texel footprint, the dual-paraboloid map's error lies at its seam, the Eq. 4.5 scores, and bad
// options.
#include <bit>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/gpu/shadow_map_culling.hpp"
#include "sombra/image/coverage_score.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/light_facing.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128, kHeight = 96;

gpu::MethodOptions shadowMap(const std::string& method, uint32_t size) {
  gpu::MethodOptions options = test::singleFrame(method);
  options.shadowMap.size = size;
  return options;
}

std::vector<uint8_t> maskOf(const Scene& scene, const gpu::MethodOptions& options, uint32_t width = kWidth,
                            uint32_t height = kHeight) {
  return test::validatedRenderer().render(scene, width, height, options, {scene.camera, {scene.light}}).masks.front();
}

void addQuad(Scene& scene, const std::string& name, const glm::vec3& corner, const glm::vec3& u, const glm::vec3& v) {
  const uint32_t first = uint32_t(scene.positions.size());
  for (const glm::vec3& p : {corner, corner + u, corner + u + v, corner + v}) scene.positions.push_back(p);
  scene.meshes.push_back({name, uint32_t(scene.triangles.size()), 2, glm::vec3(0.8f)});
  scene.triangles.push_back({first, first + 1, first + 2});
  scene.triangles.push_back({first, first + 2, first + 3});
}

// A square of half side 0.5 floating at height 1 over a ground of half side 3, the light at
// height 4 above the square's centre: the exact shadow is the square scaled by 4 / 3.
constexpr float kLightHeight = 4.0f, kSquareHeight = 1.0f, kSquareHalf = 0.5f;
Scene floatingSquare() {
  Scene scene;
  scene.name = "floating-square";
  addQuad(scene, "ground", {-3, 0, -3}, {6, 0, 0}, {0, 0, 6});
  addQuad(scene, "square", {-kSquareHalf, kSquareHeight, -kSquareHalf}, {2 * kSquareHalf, 0, 0},
          {0, 0, 2 * kSquareHalf});
  scene.light = {0.0f, kLightHeight, 0.0f, 1.0f};
  scene.camera.position = {0.0f, 5.0f, 2.5f};
  scene.camera.direction = -scene.camera.position;
  scene.camera.fovYDegrees = 30.0f;
  return scene;
}

// The distance of ground point (x, 0, z) to the boundary of the square's exact shadow.
float distanceToShadowBoundary(const glm::vec3& p) {
  const float half = kSquareHalf * kLightHeight / (kLightHeight - kSquareHeight);
  const glm::vec2 d = glm::abs(glm::vec2(p.x, p.z)) - glm::vec2(half);
  if (d.x <= 0.0f && d.y <= 0.0f) return -std::max(d.x, d.y);
  return glm::length(glm::max(d, glm::vec2(0.0f)));
}

struct Scored {
  ReferenceComparison comparison;
  std::vector<uint8_t> compared;  // the method's mask where the sample faces the light
  CoverageScores scores;
  GBuffer gbuffer;
};

// As `sombra compare` scores a method.
Scored score(const Scene& scene, const gpu::MethodOptions& options, uint32_t width = kWidth,
             uint32_t height = kHeight) {
  const gpu::Rendering r = test::validatedRenderer().render(scene, width, height, options, {scene.camera, {scene.light}});
  const ExactReferee referee(scene);
  Scored s;
  s.comparison = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
  s.compared = r.masks.front();
  std::vector<uint8_t> surface(s.compared.size());
  for (size_t i = 0; i < s.compared.size(); ++i) {
    if (!s.comparison.compared[i]) s.compared[i] = s.comparison.reference[i];
    surface[i] = r.gbuffer.triangle[i] != GBuffer::kNoHit;
  }
  s.scores = coverageScores(width, height, s.comparison.reference, s.compared, surface);
  s.gbuffer = r.gbuffer;
  return s;
}

TEST(GpuShadowMap, CullingNeverChangesTheMask) {
  Scene scene = loadScene("spheres:3x3:segments=12");
  const Bounds b = scene.bounds();
  std::mt19937 random(9);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  // A random point of the scene's box grown by `grow` of its extent on every side.
  const auto inBox = [&](float grow) {
    const glm::vec3 u(unit(random), unit(random), unit(random));
    return b.min - grow * b.extent() + (1.0f + 2.0f * grow) * u * b.extent();
  };
  uint32_t culledFaces = 0;
  for (int view = 0; view < 6; ++view) {
    scene.camera.position = inBox(0.3f) + glm::vec3(0.0f, 0.5f * b.extent().y, 0.0f);
    scene.camera.direction = inBox(-0.3f) - scene.camera.position;
    scene.camera.fovYDegrees = 30.0f + 30.0f * unit(random);
    // Lights above the ground, within and around the scene: inside and outside the view frustum.
    glm::vec3 light = inBox(0.5f);
    light.y = b.min.y + (0.2f + 1.5f * unit(random)) * b.extent().y + 0.5f;
    scene.light = glm::vec4(light, 1.0f);
    SCOPED_TRACE(testing::Message() << "view " << view);
    for (const auto& [method, variants] :
         {std::pair<std::string, std::vector<std::string>>{"cube", {"none", "objects", "efc"}},
          std::pair<std::string, std::vector<std::string>>{"dpsm", {"none", "objects", "pc"}}}) {
      std::vector<std::vector<uint8_t>> masks;
      for (const std::string& culling : variants) {
        gpu::MethodOptions options = shadowMap(method, 256);
        gpu::setOptionValue(options, method == "cube" ? gpu::MethodOption::CubeCulling : gpu::MethodOption::ParaboloidCulling,
                            culling);
        masks.push_back(maskOf(scene, options));
      }
      for (size_t i = 1; i < masks.size(); ++i)
        EXPECT_EQ(maskChecksum(masks[i]), maskChecksum(masks[0])) << method << " " << variants[i];
    }
    culledFaces +=
        6 - std::popcount(efcCubeFaces(scene, scene.camera, kWidth, kHeight, scene.light, shadowMap("cube", 256).shadowMap));
  }
  EXPECT_GT(culledFaces, 0u) << "no view let EFC cull a face: the test does not exercise it";
  test::expectNoValidationErrors(test::validatedRenderer());
}

TEST(GpuShadowMap, EveryFaceEfcKeepsCanBeNeededAndTheOthersNeverAre) {
  Scene scene = floatingSquare();
  const gpu::MethodOptions options = shadowMap("cube", 512);
  const uint32_t faces = efcCubeFaces(scene, scene.camera, kWidth, kHeight, scene.light, options.shadowMap);
  ASSERT_NE(faces, 0x3fu) << "the camera sees only the ground below the light";
  const std::vector<uint8_t> full = maskOf(scene, options);
  bool neededFaceFound = false;
  for (uint32_t face = 0; face < 6; ++face) {
    gpu::MethodOptions dropped = options;
    dropped.testHooks.shadowMapLayers = ~(1u << face);
    const bool changed = compareMasks(kWidth, kHeight, full, maskOf(scene, dropped)).differing > 0;
    if (!(faces >> face & 1u)) {
      EXPECT_FALSE(changed) << "face " << face << " was culled yet needed";
    }
    neededFaceFound = neededFaceFound || changed;
  }
  // The square's shadow is in face 3 (-y), which EFC keeps.
  EXPECT_TRUE(faces >> 3 & 1u);
  EXPECT_TRUE(neededFaceFound);
  // The bench's per-frame count of the faces drawn (Fig. 4.7) is EFC's choice.
  gpu::MethodOptions path = options;
  path.warmupFrames = 0;
  const gpu::PathTimes times =
      test::validatedRenderer().renderPath(scene, kWidth, kHeight, path, {{scene.camera, {scene.light}}}, 1);
  ASSERT_EQ(times.frameCounts.size(), 1u);
  EXPECT_EQ(times.frameCounts[0].at("shadow_map_layers"), double(std::popcount(faces)));
  test::expectNoValidationErrors(test::validatedRenderer());
}

TEST(GpuShadowMap, CubeMapAt4096DiffersOnlyWithinThreeTexelsOfTheExactShadowBoundary) {
  // On the ground, face -y's texels are 2 h / size wide at depth h below the light, and so is the
  // square's edge projected onto the ground: one texel of rasterization, one of the nearest
  // lookup and the normal offset's shift stay within three.
  const Scene scene = floatingSquare();
  const uint32_t size = 4096;
  const Scored s = score(scene, shadowMap("cube", size));
  const float texel = 2.0f * kLightHeight / float(size);
  uint64_t differing = 0;
  for (size_t i = 0; i < s.compared.size(); ++i) {
    if (s.compared[i] == s.comparison.reference[i]) continue;
    ++differing;
    const glm::vec3 p(s.gbuffer.position[i]);
    ASSERT_NEAR(p.y, 0.0f, 1e-4f) << "only the ground receives the shadow";
    EXPECT_LE(distanceToShadowBoundary(p), 3.0f * texel) << "pixel " << i;
  }
  EXPECT_LT(differing, 200u);
  EXPECT_GT(s.comparison.mask.pixels - s.comparison.mask.differing, 0u);
  test::expectNoValidationErrors(test::validatedRenderer());
}

// A 0.6 x 1.2 caster at distance 1 from a light at the origin and a wall at distance 2 behind it,
// both facing the light, seen from behind the light. At the seam: the caster and wall are
// vertical (x = 1, 2) and straddle the horizontal plane through the light, between the
// paraboloids. Otherwise the same turned by 90 degrees, below the light: at paraboloid 0's centre.
Scene casterAndWall(bool atSeam) {
  const auto place = [&](const glm::vec3& p) { return atSeam ? p : glm::vec3(p.y, -p.x, p.z); };
  Scene scene;
  addQuad(scene, "wall", place({2.0f, -2.0f, -2.0f}), place({0, 4, 0}) - place({0, 0, 0}), {0, 0, 4});
  addQuad(scene, "caster", place({1.0f, -0.6f, -0.3f}), place({0, 1.2f, 0}) - place({0, 0, 0}), {0, 0, 0.6f});
  scene.light = {0.0f, 0.0f, 0.0f, 1.0f};
  scene.camera.position = place({-1.0f, 0.0f, 0.0f});
  scene.camera.direction = place({1.0f, 0.0f, 0.0f}) - place({0, 0, 0});
  scene.camera.up = atSeam ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  scene.camera.fovYDegrees = 80.0f;
  return scene;
}

TEST(GpuShadowMap, DualParaboloidMapsChordLargeTrianglesAndJoinAtTheSeam) {
  // Sec. 4.2: the rasterizer interpolates linearly between the projected corners, but the
  // paraboloid maps the caster's straight edges to arcs that bulge outwards, so the map's caster
  // and its shadow shrink; the cube map's perspective projection keeps them straight.
  const uint32_t size = 1024, image = 256;
  const Scene centre = casterAndWall(false);
  const Scored cube = score(centre, shadowMap("cube", size), image, image);
  EXPECT_TRUE(cube.comparison.elsewhere.empty());
  const Scored dpsm = score(centre, shadowMap("dpsm", size), image, image);
  EXPECT_GT(dpsm.comparison.mask.missingShadow, 100u);
  EXPECT_GT(dpsm.comparison.mask.missingShadow, 4 * dpsm.comparison.mask.extraShadow);
  // The seam is the plane through the light across paraboloid 0's axis (-y): samples on either
  // side are looked up in either paraboloid, and the shadow of a caster across it is whole.
  const Scene seam = casterAndWall(true);
  const Scored joined = score(seam, shadowMap("dpsm", size), image, image);
  uint64_t inside = 0;
  for (size_t i = 0; i < joined.compared.size(); ++i) {
    const glm::vec3 p(joined.gbuffer.position[i]);
    // Only the wall's (triangles 0, 1) inner shadow.
    if (joined.gbuffer.triangle[i] > 1 || std::abs(p.z) > 0.5f || std::abs(p.y) > 1.1f) continue;
    ++inside;
    EXPECT_EQ(joined.compared[i], 0) << "lit at " << p.x << "," << p.y << "," << p.z;
  }
  EXPECT_GT(inside, 1000u);
  test::expectNoValidationErrors(test::validatedRenderer());
}

TEST(GpuShadowMap, PreciseMethodsScoreOneAndCubeScoresRiseWithSize) {
  for (const char* spec : {"default", "box"}) {
    const Scene scene = loadScene(spec);
    for (const std::string& variant : test::methodVariants()) {
      const size_t plus = variant.find('+');
      gpu::MethodOptions options = test::singleFrame(variant.substr(0, plus), plus != std::string::npos);
      const Scored s = score(scene, options, 96, 64);
      EXPECT_GE(s.scores.lit, 0.999) << spec << " " << variant;
      EXPECT_GE(s.scores.dark, 0.999) << spec << " " << variant;
    }
  }
  const Scene scene = loadScene("default");
  double previous = -1e9;
  std::vector<double> darks;
  for (const uint32_t size : {256u, 512u, 1024u, 2048u}) {
    const Scored s = score(scene, shadowMap("cube", size), 320, 180);
    const double sum = s.scores.lit + s.scores.dark;
    EXPECT_GE(sum, previous) << "size " << size;
    previous = sum;
    darks.push_back(s.scores.dark);
  }
  EXPECT_GT(darks.back(), darks.front() + 0.1);
  test::expectNoValidationErrors(test::validatedRenderer());
}

TEST(GpuShadowMap, SixteenBitDepthScoresAsThirtyTwoBitOnTheDefaultScene) {
  const Scene scene = loadScene("default");
  for (const char* format : {"d32", "d16"}) {
    gpu::MethodOptions options = shadowMap("cube", 1024);
    gpu::setOptionValue(options, gpu::MethodOption::SmDepthFormat, format);
    const Scored s = score(scene, options, 320, 180);
    EXPECT_GE(s.scores.lit, 0.999) << format;
    EXPECT_GE(s.scores.dark, 0.99) << format;
  }
  test::expectNoValidationErrors(test::validatedRenderer());
}

TEST(GpuShadowMap, BadOptionsAreOptionErrorsNamingTheOption) {
  using O = gpu::MethodOption;
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("box");
  const auto errorOption = [&](const gpu::MethodOptions& options) -> std::optional<O> {
    try {
      renderer.render(scene, 32, 32, options);
    } catch (const gpu::OptionError& e) {
      return e.option();
    }
    return std::nullopt;
  };
  for (const uint32_t size : {0u, 300u, 128u, 16384u}) EXPECT_EQ(errorOption(shadowMap("cube", size)), O::SmSize) << size;
  gpu::MethodOptions spot = shadowMap("sm", 256);
  spot.shadowMap.spotDirection = glm::vec3(0.0f);
  EXPECT_EQ(errorOption(spot), O::SpotDirection);
  spot.shadowMap.spotDirection.reset();
  spot.shadowMap.spotFovDegrees = 180.0f;
  EXPECT_EQ(errorOption(spot), O::SpotFov);
  gpu::MethodOptions offset = shadowMap("dpsm", 256);
  offset.shadowMap.normalOffset = -1.0f;
  EXPECT_EQ(errorOption(offset), O::NormalOffset);
  gpu::MethodOptions options;
  EXPECT_THROW(gpu::setOptionValue(options, O::SpotDirection, "0,0,0"), gpu::OptionError);
  EXPECT_THROW(gpu::setOptionValue(options, O::SpotDirection, "1,2"), gpu::OptionError);
  EXPECT_THROW(gpu::setOptionValue(options, O::SmSize, "1k"), gpu::OptionError);
  EXPECT_THROW(gpu::setOptionValue(options, O::CubeCulling, "all"), gpu::OptionError);
  // Options of other methods are refused.
  gpu::MethodOptions cssv = test::singleFrame("cssv");
  cssv.shadowMap.size = 512;
  EXPECT_EQ(errorOption(cssv), O::SmSize);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra

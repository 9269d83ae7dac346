// The light-space grid methods' own contracts besides exactness (the exactness suites cover that):
// the grid's coverage is conservative, so dpm's and ofts' masks are bit for bit the one of testing
// every triangle for every sample (dpm with lists that cannot hold one node), whatever the grid's
// size; the seams between cube faces do not leak; identical inputs give identical masks; a size
// that is not a power of two is an input error; ofts' depth bound and coverage paths and both
// methods' closed parts do not change their masks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closed_part_views.hpp"
#include "gpu_test_renderer.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 128;

const char* const kMethods[] = {"dpm", "ofts"};

gpu::MethodOptions grid(const std::string& method, uint32_t size, uint64_t nodes = 0) {
  gpu::MethodOptions options = test::singleFrame(method);
  (method == "dpm" ? options.lightGrid.dpmSize : options.lightGrid.oftsSize) = size;
  options.testHooks.lightGridNodes = nodes;
  return options;
}
gpu::MethodOptions dpm(uint32_t size, uint64_t nodes = 0) { return grid("dpm", size, nodes); }

// Every sample tests every triangle: each list overflows at its first node.
gpu::MethodOptions everyTriangle() { return dpm(16, 1); }

void addQuad(Scene& scene, const glm::vec3& centre, const glm::vec3& a, const glm::vec3& b) {
  const uint32_t first = uint32_t(scene.positions.size());
  for (const glm::vec3& p : {centre - a - b, centre + a - b, centre + a + b, centre - a + b}) scene.positions.push_back(p);
  scene.triangles.emplace_back(first, first + 1, first + 2);
  scene.triangles.emplace_back(first, first + 2, first + 3);
}

// Closes `scene`'s quads into one mesh lit from the origin and seen from `eye` towards `target`
// (up +z, vertical field `fovY`): the set-up of the tests that move given samples off their planes.
gpu::FrameView originLitView(Scene& scene, const glm::vec3& eye, const glm::vec3& target, float fovY) {
  scene.meshes.push_back({"all", 0, uint32_t(scene.triangles.size()), glm::vec3(0.8f)});
  scene.light = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  scene.camera.position = eye;
  scene.camera.direction = target - eye;
  scene.camera.up = glm::vec3(0.0f, 0.0f, 1.0f);
  scene.camera.fovYDegrees = fovY;
  return gpu::FrameView{scene.camera, {scene.light}};
}

// The pixels where the mask of `options` on the samples `given` differs from `expected`.
uint64_t differingOnGiven(gpu::Renderer& renderer, const Scene& scene, const gpu::MethodOptions& options,
                          const gpu::FrameView& view, const GBuffer& given, const std::vector<uint8_t>& expected) {
  gpu::Session session = renderer.open(scene, kSize, kSize, options);
  const std::vector<uint8_t> mask = session.render(view, given).masks.front();
  EXPECT_EQ(mask.size(), expected.size());
  uint64_t differing = 0;
  for (size_t i = 0; i < std::min(mask.size(), expected.size()); ++i) differing += mask[i] != expected[i];
  return differing;
}

// A closed box of half size 4 around `light` (its walls receive the shadows), and occluders:
// quads facing the light centred on the directions of the 12 cube-face edges and 8 corners, each
// straddling the faces it meets, at distance 1.5, plus `random` random triangles within distance
// 0.5 to 3 of the light.
Scene enclosure(const glm::vec3& light, uint32_t random, uint32_t seed) {
  Scene scene;
  scene.name = "light-grid-enclosure";
  for (int axis = 0; axis < 3; ++axis)
    for (const float side : {-4.0f, 4.0f}) {
      glm::vec3 centre(0.0f), a(0.0f), b(0.0f);
      centre[axis] = side;
      a[(axis + 1) % 3] = 4.0f;
      b[(axis + 2) % 3] = 4.0f;
      addQuad(scene, centre, a, b);
    }
  std::vector<glm::vec3> directions;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (std::abs(x) + std::abs(y) + std::abs(z) >= 2) directions.emplace_back(x, y, z);
  for (const glm::vec3& d : directions) {
    const glm::vec3 n = glm::normalize(d);
    const glm::vec3 helper = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 a = 0.25f * glm::normalize(glm::cross(n, helper));
    const glm::vec3 b = 0.25f * glm::normalize(glm::cross(n, a));
    addQuad(scene, light + 1.5f * n, a, b);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> distance(0.5f, 3.0f);
  for (uint32_t i = 0; i < random; ++i) {
    glm::vec3 d(unit(rng), unit(rng), unit(rng));
    if (glm::length(d) < 1e-3f) d = glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 centre = light + distance(rng) * glm::normalize(d);
    const uint32_t first = uint32_t(scene.positions.size());
    for (int k = 0; k < 3; ++k) scene.positions.push_back(centre + 0.3f * glm::vec3(unit(rng), unit(rng), unit(rng)));
    scene.triangles.emplace_back(first, first + 1, first + 2);
  }
  scene.meshes.push_back({"all", 0, uint32_t(scene.triangles.size()), glm::vec3(0.8f)});
  scene.light = glm::vec4(light, 1.0f);
  return scene;
}

// Cameras inside the box looking at its corners and walls, together seeing every face's seams.
std::vector<Camera> cameras() {
  std::vector<Camera> all;
  for (const glm::vec3& direction : {glm::vec3(1, 1, 1), glm::vec3(-1, -1, -1), glm::vec3(1, -1, 0.3f),
                                     glm::vec3(-1, 0.5f, -1), glm::vec3(0.2f, 1, -0.2f), glm::vec3(-0.2f, -1, 0.2f)}) {
    Camera c;
    c.position = glm::vec3(0.5f, -0.3f, 0.2f) - 2.0f * glm::normalize(direction);
    c.direction = direction;
    c.up = std::abs(direction.y) > 0.9f * glm::length(direction) ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    c.fovYDegrees = 100.0f;
    all.push_back(c);
  }
  return all;
}

uint64_t shadowedSamples(const gpu::Rendering& r) {
  uint64_t n = 0;
  for (size_t i = 0; i < r.masks.front().size(); ++i) n += r.gbuffer.triangle[i] != GBuffer::kNoHit && !r.masks.front()[i];
  return n;
}

// Occluders on every seam of the cube faces, lights at the centre and off it: the every-triangle
// mask equals the reference away from shadow boundaries, and the grids' masks equal it everywhere.
TEST(GpuLightGrid, CubeFaceSeamsDoNotLeak) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const glm::vec3& light : {glm::vec3(0.0f), glm::vec3(0.5f, 0.5f, 0.0f), glm::vec3(-0.4f, 0.4f, 0.4f)}) {
    Scene scene = enclosure(light, 0, 0);
    const ExactReferee referee(scene);
    for (const Camera& camera : cameras()) {
      SCOPED_TRACE(testing::Message() << "light " << light.x << "," << light.y << "," << light.z << " camera "
                                      << camera.direction.x << "," << camera.direction.y << "," << camera.direction.z);
      scene.camera = camera;
      const gpu::Rendering all = renderer.render(scene, kSize, kSize, everyTriangle());
      EXPECT_GT(shadowedSamples(all), 0u);
      const ReferenceComparison m = compareWithReference(referee, camera, scene.light, all.gbuffer, all.masks.front());
      EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " samples differ away from a shadow boundary";
      for (const char* method : kMethods) {
        SCOPED_TRACE(method);
        const gpu::Rendering r = renderer.render(scene, kSize, kSize, grid(method, 64));
        ASSERT_EQ(r.gbuffer.triangle, all.gbuffer.triangle);
        EXPECT_EQ(r.masks.front(), all.masks.front());
      }
    }
  }
  test::expectNoValidationErrors(renderer);
}

// Random triangles in every direction around the light: whatever the grid's size (from 16 to
// 512 texels per face, so texels from much larger to much smaller than the triangles) every
// sample finds the triangles that shadow it in its texel's list, with point and directional
// lights.
TEST(GpuLightGrid, CoverageIsConservativeForRandomTriangles) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const uint32_t seed : {1u, 2u}) {
    Scene scene = enclosure(glm::vec3(0.3f, -0.2f, 0.1f), 300, seed);
    for (const glm::vec4& light : {scene.light, glm::vec4(0.3f, 1.0f, 0.2f, 0.0f)}) {
      for (const Camera& camera : {cameras()[0], cameras()[1]}) {
        SCOPED_TRACE(testing::Message() << "seed " << seed << " light w " << light.w);
        const gpu::FrameView view{camera, {light}};
        const gpu::Rendering all = renderer.render(scene, kSize, kSize, everyTriangle(), view);
        EXPECT_GT(shadowedSamples(all), 0u);
        for (const char* method : kMethods)
          for (const uint32_t size : {16u, 64u, 512u}) {
            SCOPED_TRACE(testing::Message() << method << " " << size);
            const gpu::Rendering r = renderer.render(scene, kSize, kSize, grid(method, size), view);
            EXPECT_EQ(r.masks.front(), all.masks.front());
          }
      }
    }
  }
  test::expectNoValidationErrors(renderer);
}

// Slivers a texel thin and about 60 texels long on a 512-texel grid, along both axes of the light's
// +z face, in front of a receiver just behind them: their coverage's rows are wider than the 32
// texels that coverFace() tests at a time (light_grid_coverage.glslh), yet below the whole-face
// rule's 256 texels, so each row takes two runs. Every texel of both runs keeps the sliver: the
// masks equal the every-triangle mask (with each run's 32nd texel left out, dpm's and ofts' masks
// lose shadowed samples).
TEST(GpuLightGrid, RowsWiderThanOneRunOfTexelsKeepTheirTriangles) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene;
  scene.name = "light-grid-slivers";
  addQuad(scene, glm::vec3(0.0f, 0.0f, 1.05f), glm::vec3(0.3f, 0.0f, 0.0f), glm::vec3(0.0f, 0.3f, 0.0f));
  for (int i = -6; i <= 6; ++i) {
    const float offset = 0.02f * float(i);
    addQuad(scene, glm::vec3(0.0f, offset, 1.0f), glm::vec3(0.12f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0015f, 0.0f));
    addQuad(scene, glm::vec3(offset + 0.01f, 0.0f, 1.0f), glm::vec3(0.0015f, 0.0f, 0.0f), glm::vec3(0.0f, 0.12f, 0.0f));
  }
  const gpu::FrameView view = originLitView(scene, glm::vec3(0.25f, 0.2f, 0.3f), glm::vec3(0.0f, 0.0f, 1.05f), 30.0f);
  const gpu::Rendering all = renderer.render(scene, kSize, kSize, everyTriangle(), view);
  EXPECT_GT(shadowedSamples(all), 500u);
  for (const char* method : kMethods) {
    SCOPED_TRACE(method);
    const gpu::Rendering r = renderer.render(scene, kSize, kSize, grid(method, 512), view);
    ASSERT_EQ(r.gbuffer.triangle, all.gbuffer.triangle);
    EXPECT_EQ(r.masks.front(), all.masks.front());
  }
  test::expectNoValidationErrors(renderer);
}

// The lists' order depends on the device's scheduling, the mask does not: the same input twice,
// over several frames, by both methods, and with a small node pool that overflows some of dpm's
// lists, give the same mask.
TEST(GpuLightGrid, IdenticalInputsGiveIdenticalMasks) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::Rendering first = renderer.render(scene, kSize, kSize, dpm(512));
  EXPECT_GT(shadowedSamples(first), 0u);
  EXPECT_EQ(renderer.render(scene, kSize, kSize, dpm(512, 2000)).masks, first.masks);
  for (const char* method : kMethods) {
    SCOPED_TRACE(method);
    gpu::MethodOptions several = grid(method, 512);
    several.warmupFrames = 2;
    several.measuredFrames = 3;
    EXPECT_EQ(renderer.render(scene, kSize, kSize, grid(method, 512)).masks, first.masks);
    EXPECT_EQ(renderer.render(scene, kSize, kSize, several).masks, first.masks);
  }
  test::expectNoValidationErrors(renderer);
}

// ofts' variants: the depth bound off and on, coverage by compute, by rasterization with
// VK_EXT_conservative_rasterization (where the device has it) and by triangles enlarged in the
// geometry shader (the device told to lack the extension), reprojection (threshold > 0) on a heat
// map of kHeatSize texels per face in `rectangles` rectangles per face, and a pool of poolNodes
// nodes (0: ofts' own sizing) that the samples whose error boxes span several texels overflow.
struct OftsVariant {
  const char* name;
  bool depthBound;
  const char* coverage;
  bool withoutExtension;
  uint32_t threshold = 0;
  uint64_t poolNodes = 0;
  uint32_t rectangles = 1;
};
constexpr uint32_t kHeatSize = 16;
const OftsVariant kOftsVariants[] = {{"compute, no depth bound", false, "compute", false},
                                     {"compute", true, "compute", false},
                                     {"compute, a pool of one node", true, "compute", false, 0, 1},
                                     {"raster (enlarged)", true, "raster", true},
                                     {"raster (enlarged), no depth bound", false, "raster", true}};
// Thresholds low enough that every face with samples gets a reprojected layer.
const OftsVariant kOftsReprojectionVariants[] = {{"reprojection 1", true, "compute", false, 1},
                                                 {"reprojection 3, no depth bound", false, "compute", false, 3}};
const OftsVariant kOftsExtensionVariants[] = {{"raster (extension)", true, "raster", false},
                                              {"raster (extension), no depth bound", false, "raster", false}};
constexpr const char* kExtensionPath = "raster (VK_EXT_conservative_rasterization)";
constexpr const char* kEnlargedPath = "raster (triangles enlarged in a geometry shader)";

gpu::Renderer& rendererWithoutConservativeRasterization() {
  test::validatedRenderer();  // sets up the runtime directory
  static gpu::Renderer renderer(gpu::DeviceOptions{"", true, {"conservativeRasterization"}});
  return renderer;
}

gpu::Renderer& rendererOf(const OftsVariant& v) {
  return v.withoutExtension ? rendererWithoutConservativeRasterization() : test::validatedRenderer();
}

gpu::MethodOptions ofts(const OftsVariant& v, uint32_t size) {
  gpu::MethodOptions options = grid("ofts", size);
  options.lightGrid.oftsDepthBound = v.depthBound;
  gpu::setOptionValue(options, gpu::MethodOption::OftsCoverage, v.coverage);
  options.lightGrid.oftsReprojectionThreshold = v.threshold;
  options.lightGrid.oftsReprojectionRectangles = v.rectangles;
  options.lightGrid.oftsHeatSize = kHeatSize;
  options.testHooks.oftsPoolNodes = v.poolNodes;
  return options;
}

// Each of `variants` gives the every-triangle mask bit for bit on the seams' geometry and on
// random triangles, with point and directional lights, grids from coarser to finer than the
// triangles.
template <size_t N>
void expectEveryTriangleMask(const OftsVariant (&variants)[N]) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const auto compare = [&](const Scene& scene, const gpu::FrameView& view, const std::vector<uint32_t>& sizes) {
    const gpu::Rendering all = renderer.render(scene, kSize, kSize, everyTriangle(), view);
    EXPECT_GT(shadowedSamples(all), 0u);
    for (const OftsVariant& v : variants)
      for (const uint32_t size : sizes) {
        SCOPED_TRACE(testing::Message() << v.name << " " << size);
        const gpu::Rendering r = rendererOf(v).render(scene, kSize, kSize, ofts(v, size), view);
        ASSERT_EQ(r.gbuffer.triangle, all.gbuffer.triangle);
        EXPECT_EQ(r.masks.front(), all.masks.front());
        // The reprojection did list samples in a second layer: with more samples than the threshold
        // times the heat texels of all six faces, some heat texel holds more than the threshold.
        if (v.threshold > 0) {
          const auto hits = std::count_if(r.gbuffer.triangle.begin(), r.gbuffer.triangle.end(),
                                          [](uint32_t t) { return t != GBuffer::kNoHit; });
          EXPECT_GT(uint64_t(hits), uint64_t(v.threshold) * 6 * kHeatSize * kHeatSize);
        }
      }
  };
  for (const glm::vec3& light : {glm::vec3(0.0f), glm::vec3(-0.4f, 0.4f, 0.4f)}) {
    Scene scene = enclosure(light, 0, 0);
    for (const Camera& camera : {cameras()[0], cameras()[3], cameras()[4]}) {
      SCOPED_TRACE(testing::Message() << "seams, light " << light.x << "," << light.y << "," << light.z);
      compare(scene, gpu::FrameView{camera, {scene.light}}, {64u});
    }
  }
  Scene scene = enclosure(glm::vec3(0.3f, -0.2f, 0.1f), 300, 1);
  for (const glm::vec4& light : {scene.light, glm::vec4(0.3f, 1.0f, 0.2f, 0.0f)}) {
    SCOPED_TRACE(testing::Message() << "random triangles, light w " << light.w);
    compare(scene, gpu::FrameView{cameras()[0], {light}}, {16u, 256u});
  }
  test::expectNoValidationErrors(renderer);
  test::expectNoValidationErrors(rendererWithoutConservativeRasterization());
}

// `sombra methods` reports what --ofts-coverage runs: auto is compute, raster the extension where
// the device has it, else the enlarged triangles.
TEST(GpuLightGrid, OftsCoverageIsReported) {
  using Coverage = gpu::LightGridOptions::Coverage;
  gpu::Renderer& renderer = test::validatedRenderer();
  EXPECT_EQ(renderer.oftsCoverage(Coverage::Auto), "compute");
  EXPECT_EQ(renderer.oftsCoverage(Coverage::Compute), "compute");
  const std::string raster = renderer.oftsCoverage(Coverage::Raster);
  EXPECT_TRUE(raster == kExtensionPath || raster == kEnlargedPath) << raster;
  EXPECT_EQ(rendererWithoutConservativeRasterization().oftsCoverage(Coverage::Raster), kEnlargedPath);
  gpu::MethodOptions options;
  EXPECT_THROW(gpu::setOptionValue(options, gpu::MethodOption::OftsCoverage, "mesh"), gpu::OptionError);
}

TEST(GpuLightGrid, OftsVariantsGiveTheSameMask) { expectEveryTriangleMask(kOftsVariants); }

TEST(GpuLightGrid, OftsReprojectionGivesTheSameMask) { expectEveryTriangleMask(kOftsReprojectionVariants); }

// Several reprojected rectangles per face (threshold 1 on a 16² heat map: most of the 3 x 3 parts
// of each face's rectangle hold texels over it), each sample in the first that holds it: the
// every-triangle mask on random triangles, with point and directional lights.
TEST(GpuLightGrid, OftsReprojectionRectanglesGiveTheSameMask) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const OftsVariant v{"reprojection 1, 9 rectangles", true, "compute", false, 1, 0, 9};
  const Scene scene = enclosure(glm::vec3(0.3f, -0.2f, 0.1f), 300, 1);
  for (const glm::vec4& light : {scene.light, glm::vec4(0.3f, 1.0f, 0.2f, 0.0f)}) {
    SCOPED_TRACE(testing::Message() << "light w " << light.w);
    const gpu::FrameView view{cameras()[0], {light}};
    const gpu::Rendering all = renderer.render(scene, kSize, kSize, everyTriangle(), view);
    EXPECT_GT(shadowedSamples(all), 0u);
    EXPECT_EQ(renderer.render(scene, kSize, kSize, ofts(v, 64), view).masks.front(), all.masks.front());
  }
  test::expectNoValidationErrors(renderer);
}

// The cube face whose pyramid holds light-relative d (the largest component, the lowest axis on
// ties), 2 axis + (negative).
int cubeFace(const glm::vec3& d) {
  const glm::vec3 m = glm::abs(d);
  const int a = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
  return 2 * a + (d[a] < 0.0f ? 1 : 0);
}

// A sample whose float point is on one cube face and its exact point on the next: the light at
// the origin, the wall x = 4, and a quad at x = 1.5 over y / x in [0.9, 0.9835] (z / x
// in [-0.3, 0.3]) whose shadow on the wall x = 4 lies in the +x face's pyramid, and whose coverage
// of the +y face (32 texels a side, margin a quarter texel) lies past the face. A caller's G-buffer
// of the wall seen near that edge, each sample moved kShift off its plane towards the camera (its
// error then kShift and a little): the wall's samples with y in (4 - kShift, 3.934) have float
// points on the +y face and exact points on the +x face in the quad's shadow. Their error boxes
// (14 texels a side) reach past the +y face, so they are listed there and on the +x face (a pool
// with room for every sample's nodes), where the quad covers them; the masks are the
// every-triangle mask, also with reprojection (no sample in
// view is listed on its own face alone, so the heat map is empty: the faces of those listed on
// several faces must not be skipped).
TEST(GpuLightGrid, OftsSamplesAcrossFaceEdgesAreListedOnBothFaces) {
  constexpr float kShift = 0.08f;
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene;
  scene.name = "light-grid-face-edge";
  addQuad(scene, glm::vec3(4.0f, 0.0f, 0.0f), glm::vec3(0.0f, 4.0f, 0.0f), glm::vec3(0.0f, 0.0f, 4.0f));
  addQuad(scene, glm::vec3(1.5f, 1.5f * 0.94175f, 0.0f), glm::vec3(0.0f, 1.5f * 0.04175f, 0.0f),
          glm::vec3(0.0f, 0.0f, 0.45f));
  const gpu::FrameView view =
      originLitView(scene, glm::vec3(2.8f, 3.2f, 0.0f), glm::vec3(4.0f, 3.927f, 0.0f), 9.0f);
  GBuffer given = renderer.render(scene, kSize, kSize, everyTriangle(), view).gbuffer;
  for (size_t i = 0; i < given.triangle.size(); ++i)
    if (given.triangle[i] != GBuffer::kNoHit) given.position[i] += kShift * given.normal[i];
  gpu::Session referee = renderer.open(scene, kSize, kSize, everyTriangle());
  const std::vector<uint8_t> all = referee.render(view, given).masks.front();
  uint64_t crossing = 0;
  for (size_t i = 0; i < all.size(); ++i)
    crossing += given.triangle[i] != GBuffer::kNoHit && all[i] == 0 &&
                cubeFace(given.position[i]) != cubeFace(given.position[i] - kShift * given.normal[i]);
  EXPECT_GT(crossing, 100u);
  for (const OftsVariant& v : {kOftsVariants[1], kOftsReprojectionVariants[0]}) {
    SCOPED_TRACE(v.name);
    gpu::MethodOptions options = ofts(v, 32);
    options.testHooks.oftsPoolNodes = uint64_t(kSize) * kSize * 512;
    EXPECT_EQ(differingOnGiven(renderer, scene, options, view, given, all), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

// Samples whose boxes (projectionError(), light_grid.glslh) span a few texels inside their face,
// where most of the box is needed: the light at the origin, a wall through (4, 0, 0) at 45 degrees
// (normal (-1, 1, 0) / sqrt 2) and a small quad at x = 2 (y / x in [-0.02, 0.02], z / x in
// [-0.05, 0.05]: few texels, so in the texels' lists, not the face's). A caller's G-buffer of the
// wall, each sample moved kShift off its plane towards the light (its error then kShift and a
// little): its texel coordinates move by about 0.7 of the bound, past a texel boundary of the
// 256-texel grid for every sample. The masks are the every-triangle mask; with a bound a quarter of
// this one dpm's differs in 16 pixels.
TEST(GpuLightGrid, SamplesOffTheirPlanesNeedMostOfTheirBoxes) {
  constexpr float kShift = 0.1f;
  constexpr uint32_t kGrid = 256;
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene;
  scene.name = "light-grid-tilted-wall";
  const float r = std::sqrt(0.5f);
  addQuad(scene, glm::vec3(4.0f, 0.0f, 0.0f), glm::vec3(2.0f * r, 2.0f * r, 0.0f), glm::vec3(0.0f, 0.0f, 2.0f));
  addQuad(scene, glm::vec3(2.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.04f, 0.0f), glm::vec3(0.0f, 0.0f, 0.1f));
  const gpu::FrameView view = originLitView(scene, glm::vec3(1.0f, 1.5f, 0.0f), glm::vec3(4.0f, 0.0f, 0.0f), 50.0f);
  GBuffer given = renderer.render(scene, kSize, kSize, everyTriangle(), view).gbuffer;
  const glm::vec3 towardsLight(-r, r, 0.0f);
  const auto texel = [&](const glm::vec3& d) {
    return glm::ivec2(glm::floor((glm::vec2(d.y, d.z) / d.x + 1.0f) * 0.5f * float(kGrid)));
  };
  uint64_t moved = 0;
  for (size_t i = 0; i < given.triangle.size(); ++i) {
    if (given.triangle[i] == GBuffer::kNoHit || given.triangle[i] >= 2) continue;
    const glm::vec3 exact = given.position[i];
    given.position[i] += kShift * towardsLight;
    moved += texel(exact) != texel(given.position[i]);
  }
  gpu::Session referee = renderer.open(scene, kSize, kSize, everyTriangle());
  const std::vector<uint8_t> all = referee.render(view, given).masks.front();
  uint64_t shadowed = 0;
  for (size_t i = 0; i < all.size(); ++i) shadowed += given.triangle[i] < 2 && all[i] == 0;
  EXPECT_GT(moved, 8000u);
  EXPECT_GT(shadowed, 64u);
  for (const char* method : kMethods) {
    SCOPED_TRACE(method);
    EXPECT_EQ(differingOnGiven(renderer, scene, grid(method, kGrid), view, given, all), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

// The rasterization path has no reprojected layer: the combination is refused, not run without it.
TEST(GpuLightGrid, OftsReprojectionWithRasterIsAnOptionError) {
  const OftsVariant raster{"raster, reprojection", true, "raster", true, 1};
  try {
    rendererOf(raster).render(loadScene("cube-edge"), 32, 32, ofts(raster, 64));
    ADD_FAILURE() << "no error";
  } catch (const gpu::OptionError& e) {
    EXPECT_EQ(e.option(), gpu::MethodOption::OftsReprojectionThreshold);
    EXPECT_NE(e.problem().find("ofts-coverage raster"), std::string::npos) << e.what();
  }
}

// The extension's path, on the devices that have it (lavapipe does not).
TEST(GpuLightGrid, OftsConservativeRasterizationGivesTheSameMask) {
  if (test::validatedRenderer().oftsCoverage(gpu::LightGridOptions::Coverage::Raster) != kExtensionPath)
    GTEST_SKIP() << "this device lacks VK_EXT_conservative_rasterization";
  expectEveryTriangleMask(kOftsExtensionVariants);
}

// ofts traverses none of the triangles a light's closed parts drop: the mask of traversing every
// triangle, with fewer triangle-sample tests and texel visits, for a point light outside the
// spheres, one inside a sphere (its part keeps the triangles facing away) and a directional light.
TEST(GpuLightGrid, OftsClosedPartsKeepTheMaskWithFewerTests) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  gpu::MethodOptions off = test::singleFrame("ofts");
  off.lightGrid.oftsClosedParts = false;
  const gpu::MethodOptions on = test::singleFrame("ofts");
  ASSERT_TRUE(on.lightGrid.oftsClosedParts);
  for (const glm::vec4& light : test::closedPartLights(scene)) {
    SCOPED_TRACE(testing::Message() << "light " << light.x << "," << light.y << "," << light.z << "," << light.w);
    const gpu::FrameView view{scene.camera, {light}};
    const gpu::Rendering all = renderer.render(scene, kSize, kSize, off, view);
    EXPECT_GT(shadowedSamples(all), 0u);
    EXPECT_EQ(renderer.render(scene, kSize, kSize, on, view).masks.front(), all.masks.front());
    const std::map<std::string, double> dropped = test::frameWorkCounts(renderer, scene, kSize, kSize, on, view),
                                        kept = test::frameWorkCounts(renderer, scene, kSize, kSize, off, view);
    EXPECT_LT(dropped.at("ofts_triangle_sample_tests"), kept.at("ofts_triangle_sample_tests"));
    EXPECT_LT(dropped.at("ofts_texel_visits"), kept.at("ofts_texel_visits"));
  }
  test::expectNoValidationErrors(renderer);
}

// dpm lists none of the triangles a light's closed parts drop and decides none of them where it
// tests every triangle: the mask of listing every triangle, bit for bit, with or without the lists
// (every list overflowed), and the referee's away from shadow boundaries, with fewer
// triangle-sample decisions and shorter lists, for a point light outside the spheres, one inside a
// sphere (its part keeps the triangles facing away) and a directional light.
TEST(GpuLightGrid, DpmClosedPartsKeepTheMaskWithFewerTests) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const ExactReferee referee(scene);
  gpu::MethodOptions off = test::singleFrame("dpm"), everyOff = everyTriangle();
  off.lightGrid.dpmClosedParts = everyOff.lightGrid.dpmClosedParts = false;
  const gpu::MethodOptions on = test::singleFrame("dpm"), everyOn = everyTriangle();
  ASSERT_TRUE(on.lightGrid.dpmClosedParts && everyOn.lightGrid.dpmClosedParts);
  for (const glm::vec4& light : test::closedPartLights(scene)) {
    SCOPED_TRACE(testing::Message() << "light " << light.x << "," << light.y << "," << light.z << "," << light.w);
    const gpu::FrameView view{scene.camera, {light}};
    const gpu::Rendering all = renderer.render(scene, kSize, kSize, off, view);
    EXPECT_GT(shadowedSamples(all), 0u);
    const gpu::Rendering r = renderer.render(scene, kSize, kSize, on, view);
    EXPECT_EQ(r.masks.front(), all.masks.front());
    const ReferenceComparison m = compareWithReference(referee, scene.camera, light, r.gbuffer, r.masks.front());
    EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " samples differ away from a shadow boundary";
    const gpu::Rendering every = renderer.render(scene, kSize, kSize, everyOff, view);
    EXPECT_EQ(every.masks.front(), all.masks.front());
    EXPECT_EQ(renderer.render(scene, kSize, kSize, everyOn, view).masks.front(), all.masks.front());
    const std::map<std::string, double> dropped = test::frameWorkCounts(renderer, scene, kSize, kSize, on, view),
                                        kept = test::frameWorkCounts(renderer, scene, kSize, kSize, off, view);
    EXPECT_LT(dropped.at("dpm_triangle_tests"), kept.at("dpm_triangle_tests"));
    EXPECT_LT(dropped.at("dpm_list_length"), kept.at("dpm_list_length"));
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuLightGrid, SizeOutOfRangeIsAnInputError) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  for (const char* method : kMethods)
    for (const uint32_t size : {0u, 8u, 100u, 8192u}) {
      SCOPED_TRACE(testing::Message() << method << " " << size);
      EXPECT_THROW(renderer.render(scene, 32, 32, grid(method, size)), InputError);
    }
}

}  // namespace
}  // namespace sombra

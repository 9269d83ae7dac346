// Cameras on, and 1e-6 of the scene's diagonal beside, the planes of shadow-volume sides (the
// plane through the light and a silhouette edge), a camera path crossing such a plane, and a
// camera inside more than 255 volumes: every stencil method's mask against the exact reference,
// under --counting auto (stencil and float counter) and zfail; forced zpass refuses the views
// whose sides come near the camera and counts the others exactly (stencil/near_pyramid.hpp).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "reference/hand_scenes.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/silhouette/encoding.hpp"
#include "sombra/silhouette/silhouette.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;

// Every stencil method; on scenes of thousands of triangles, tssv-triangle-single-pass (seconds a
// frame on lavapipe) only on the small ones.
std::vector<std::string> stencilMethods(bool large = false) {
  std::vector<std::string> methods;
  for (const gpu::MethodTraits& m : gpu::methodTraits())
    if (m.onDevice && m.stencil() && !(large && m.name == "tssv-triangle-single-pass")) methods.push_back(m.name);
  return methods;
}

gpu::MethodOptions options(const std::string& method, const std::string& counting, const std::string& counter) {
  gpu::MethodOptions o = test::singleFrame(method);
  gpu::setOptionValue(o, gpu::MethodOption::Counting, counting);
  gpu::setOptionValue(o, gpu::MethodOption::VolumeCounter, counter);
  return o;
}

// The camera moved by `offset` times the scene's diagonal along the unit normal `n`.
Camera beside(Camera c, const Scene& scene, const glm::vec3& n, double offset) {
  c.position = glm::vec3(glm::dvec3(c.position) + offset * double(scene.bounds().diagonal()) * glm::dvec3(n));
  return c;
}

struct SideCameras {
  std::string name;
  Scene scene;
  std::vector<Camera> cameras;  // on the plane, then 1e-6 of the diagonal to either side
  std::vector<Camera> clear;    // 1e-2 of the diagonal beside it: forced z-pass counts these
  bool large = false;           // thousands of triangles
  bool floatCounter = true;     // also counted with the float counter
};

// The ground and occluder of hand_scenes.hpp with the light straight above the occluder's edge
// x = 1: that edge's side lies in the plane x = 1, which holds the camera exactly.
SideCameras occluderEdgePlane() {
  SideCameras s{"occluder-edge-plane", test::groundAndOccluder({1.0f, 10.0f, 0.0f, 1.0f}), {}, {}, false, true};
  const Camera on = test::lookingAt({1.0f, 0.5f, 0.0f}, {1.0f, 0.0f, -1.0f});
  const glm::vec3 n(1.0f, 0.0f, 0.0f);
  s.cameras = {on, beside(on, s.scene, n, 1e-6), beside(on, s.scene, n, -1e-6)};
  s.clear = {beside(on, s.scene, n, 1e-2), beside(on, s.scene, n, -1e-2)};
  return s;
}

// The default scene: the planes through its light and two of its silhouette edges, the camera in
// each plane a little way behind the edge from the light (inside the side), looking at the scene.
SideCameras silhouettePlanes() {
  SideCameras s{"default-silhouette-planes", makeProceduralScene("default"), {}, {}, true, false};
  const EdgeAdjacency adjacency = buildAdjacency(s.scene);
  const Silhouette silhouette = extractSilhouette(adjacency, s.scene.light);
  const glm::vec3 light = glm::vec3(s.scene.light) / s.scene.light.w;
  const glm::vec3 centre = s.scene.bounds().center();
  uint32_t picked = 0;
  for (size_t i = 0; i < silhouette.encoded.size() && picked < 2; i += silhouette.encoded.size() / 7 + 1) {
    const uint32_t edge = adjacency.instanceEdge[decodeInstance(silhouette.encoded[i], silhouette.bitsPerMultiplicity)];
    const glm::vec3 a = adjacency.vertices[adjacency.edgeA[edge]], b = adjacency.vertices[adjacency.edgeB[edge]];
    if (a.y == 0.0f && b.y == 0.0f) continue;  // the ground's rim
    const glm::vec3 m = 0.5f * (a + b);
    const glm::vec3 on = m + 0.15f * (m - light);
    if (on.y < 0.05f) continue;
    const glm::vec3 n = glm::normalize(glm::cross(b - a, light - a));
    const Camera c = test::lookingAt(on, centre);
    for (const double offset : {0.0, 1e-6, -1e-6}) s.cameras.push_back(beside(c, s.scene, n, offset));
    s.clear.push_back(beside(c, s.scene, n, 1e-2));
    ++picked;
  }
  EXPECT_EQ(picked, 2u);
  return s;
}

// Masks of every camera for one method and configuration, compared with the reference; returns
// the pixels wrong away from boundaries, summed.
uint64_t wrongPixels(gpu::Renderer& renderer, const ExactReferee& referee, const Scene& scene,
                     const std::vector<Camera>& cameras, const gpu::MethodOptions& o, const std::string& trace) {
  gpu::Session session = renderer.open(scene, kWidth, kHeight, o);
  uint64_t wrong = 0;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const gpu::Rendering r = session.render(gpu::FrameView{cameras[i], {scene.light}});
    const ReferenceComparison m = compareWithReference(referee, cameras[i], scene.light, r.gbuffer, r.masks.front());
    EXPECT_GT(m.comparedPixels, kWidth * kHeight / 8) << trace << " camera " << i;
    EXPECT_TRUE(m.elsewhere.empty()) << trace << " camera " << i << ": " << m.elsewhere.size() << " of "
                                     << m.comparedPixels << " pixels wrong";
    wrong += m.elsewhere.size();
  }
  return wrong;
}

void expectExactOnSides(const SideCameras& s) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const ExactReferee referee(s.scene);
  std::vector<std::pair<const char*, const char*>> configurations = {{"auto", "stencil"}, {"zfail", "auto"}};
  if (s.floatCounter) configurations.emplace_back("auto", "float");
  for (const std::string& method : stencilMethods(s.large)) {
    for (const auto& [counting, counter] : configurations) {
      const std::string trace = s.name + " " + method + " " + counting + " " + counter;
      wrongPixels(renderer, referee, s.scene, s.cameras, options(method, counting, counter), trace);
    }
    // Forced z-pass refuses a camera on or beside a side, and then, in the same session, counts
    // those well clear of it.
    gpu::Session session = renderer.open(s.scene, kWidth, kHeight, options(method, "zpass", "auto"));
    for (const Camera& c : s.cameras)
      EXPECT_THROW(session.render(gpu::FrameView{c, {s.scene.light}}), InputError) << s.name << " " << method;
    for (const Camera& c : s.clear) {
      const gpu::Rendering r = session.render(gpu::FrameView{c, {s.scene.light}});
      const ReferenceComparison m = compareWithReference(referee, c, s.scene.light, r.gbuffer, r.masks.front());
      EXPECT_TRUE(m.elsewhere.empty()) << s.name << " " << method << " zpass: " << m.elsewhere.size() << " wrong";
    }
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuCameraOnSide, CameraInTheOccludersSidePlane) { expectExactOnSides(occluderEdgePlane()); }

TEST(GpuCameraOnSide, CameraInSilhouettePlanesOfTheDefaultScene) { expectExactOnSides(silhouettePlanes()); }

// A camera path through the side plane x = 1 of the occluder's edge, with frames exactly on it and
// within 1e-6 of it: no frame differs from the reference away from boundaries.
TEST(GpuCameraOnSide, PathThroughAShadowBoundary) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = test::groundAndOccluder({1.0f, 10.0f, 0.0f, 1.0f});
  const ExactReferee referee(scene);
  std::vector<Camera> path;
  for (const double x : {0.9, 0.999, 1.0 - 1e-5, 1.0 - 1e-6, 1.0, 1.0 + 1e-6, 1.0 + 1e-5, 1.001, 1.1})
    path.push_back(test::lookingAt({float(x), 0.5f, 0.2f}, {float(x) + 0.3f, 0.0f, -1.0f}));
  for (const std::string& method : stencilMethods())
    EXPECT_EQ(wrongPixels(renderer, referee, scene, path, options(method, "auto", "auto"), method), 0u) << method;
  test::expectNoValidationErrors(renderer);
}

// Under stack:256 the camera between the ground and the lowest plate is inside all 256 volumes; it
// looks at lit ground beyond the stack's shadow. Its count must be added whole: the float counter,
// which the pass takes for this light, once got it modulo 256 and shadowed the lit ground.
TEST(GpuCameraOnSide, CameraInsideMoreThan255Volumes) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = makeProceduralScene("stack:256");
  const ExactReferee referee(scene);
  const std::vector<Camera> cameras = {test::lookingAt({0.0f, 0.5f, 0.0f}, {3.0f, 0.0f, 1.0f}),
                                       test::lookingAt({0.3f, 0.9f, -0.2f}, {-2.0f, 0.0f, -3.0f})};
  for (const std::string& method : stencilMethods())
    for (const char* counting : {"auto", "zpass"})
      wrongPixels(renderer, referee, scene, cameras, options(method, counting, "auto"), method + " " + counting);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra

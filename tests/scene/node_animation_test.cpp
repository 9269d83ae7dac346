// A glTF's node animation through Assimp: the still import is the pose at 0 s, the posed positions
// at other times are the hand-computed ones (translation linear, rotation slerp, through the node
// hierarchy, clamped outside the keys), the still node stays bit for bit, the import in the
// watchdog's child brings the animation back, and bad channels are errors naming the file.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "scene/animated_gltf.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/scene/node_animation.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

class NodeAnimationTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("sombra_node_animation_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    dirs_.push_back(dir);
    return (dir / name).string();
  }
  void TearDown() override {
    for (const auto& d : dirs_) std::filesystem::remove_all(d);
  }
  std::vector<std::filesystem::path> dirs_;
};

// The box vertex `v` at `t` by hand: R_y(45 deg * clamp(t - 1, 0, 2)) * (v + T(t)).
glm::dvec3 boxByHand(const glm::vec3& v, double t) {
  const double tt = std::clamp(t, 0.0, 2.0);
  const glm::dvec3 translation = tt <= 1.0 ? glm::dvec3(1.0, 2.0 * tt, 0.0) : glm::dvec3(1.0, 2.0, 4.0 * (tt - 1.0));
  const glm::dvec3 p = glm::dvec3(v) + translation;
  const double angle = std::numbers::pi / 4.0 * std::clamp(t - 1.0, 0.0, 2.0);
  return {p.x * std::cos(angle) + p.z * std::sin(angle), p.y, -p.x * std::sin(angle) + p.z * std::cos(angle)};
}

void expectPose(const Scene& scene, const std::vector<glm::vec3>& posed, double t) {
  SCOPED_TRACE(t);
  ASSERT_EQ(scene.meshes.size(), 2u);
  ASSERT_EQ(scene.meshes[0].name, "box");
  ASSERT_EQ(posed.size(), 12u);
  const std::vector<glm::vec3> corners = test::animatedBoxCorners();
  for (size_t i = 0; i < 8; ++i) {
    const glm::dvec3 want = boxByHand(corners[i], t);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(posed[i][c], want[c], 1e-5) << "corner " << i;
  }
  // The floor's node is still: its positions are the file's, bit for bit.
  EXPECT_EQ(std::memcmp(posed.data() + 8, scene.positions.data() + 8, 4 * sizeof(glm::vec3)), 0);
}

TEST_F(NodeAnimationTest, PosesTheHierarchyAtEachTime) {
  const std::string file = test::writeAnimatedGltf(path("box.gltf"));
  for (const double timeout : {0.0, 30.0}) {  // in this process, and in the watchdog's child
    SCOPED_TRACE(timeout);
    ImportOptions options;
    options.timeoutSeconds = timeout;
    const Scene scene = loadScene(file, options);
    ASSERT_NE(scene.nodeAnimation, nullptr);
    const auto animation = SceneAnimation::of(scene);
    ASSERT_TRUE(animation.has_value());
    EXPECT_EQ(animation->motion(), SceneAnimation::Motion::Nodes);

    // The still import is the pose at 0 s (the channel's (1, 0, 0), not the node's (5, 5, 5)),
    // exactly: no rotation yet, and v + 1 is a float.
    const std::vector<glm::vec3> corners = test::animatedBoxCorners();
    for (size_t i = 0; i < 8; ++i) EXPECT_EQ(scene.positions[i], corners[i] + glm::vec3(1, 0, 0)) << i;
    const std::vector<glm::vec3> zero = animation->positionsAt(0.0);
    EXPECT_EQ(std::memcmp(zero.data(), scene.positions.data(), zero.size() * sizeof(glm::vec3)), 0);

    // Translation alone is exact up to 1 s.
    const std::vector<glm::vec3> half = animation->positionsAt(0.5);
    for (size_t i = 0; i < 8; ++i) EXPECT_EQ(half[i], corners[i] + glm::vec3(1, 1, 0)) << i;
    for (const double t : {-1.0, 0.25, 1.0, 1.5, 2.0, 2.5, 3.0, 7.0}) expectPose(scene, animation->positionsAt(t), t);
    // Beyond the last keys the pose holds.
    const std::vector<glm::vec3> last = animation->positionsAt(3.0);
    const std::vector<glm::vec3> later = animation->positionsAt(100.0);
    EXPECT_EQ(std::memcmp(last.data(), later.data(), last.size() * sizeof(glm::vec3)), 0);
  }
}

TEST_F(NodeAnimationTest, AGroundAddedAfterwardsStays) {
  Scene scene = loadScene(test::writeAnimatedGltf(path("box.gltf")));
  const size_t fileCount = scene.positions.size();
  scene.positions.emplace_back(-0.0f, 3.0f, 1e-30f);
  const auto moved = SceneAnimation::of(scene)->positionsAt(2.0);
  ASSERT_EQ(moved.size(), fileCount + 1);
  EXPECT_EQ(std::memcmp(&moved.back(), &scene.positions.back(), sizeof(glm::vec3)), 0);
  expectPose(scene, std::vector<glm::vec3>(moved.begin(), moved.begin() + fileCount), 2.0);
}

TEST_F(NodeAnimationTest, AFileWithoutAnimationHasNone) {
  // The same file without its "animations": the still import of the node's own transform.
  const std::string animated = test::writeAnimatedGltf(path("box.gltf"));
  std::ifstream in(animated);
  std::string json((std::istreambuf_iterator<char>(in)), {});
  const size_t begin = json.find("\"animations\"");
  const size_t end = json.find("\"bufferViews\"");
  json.erase(begin, end - begin);
  const std::string still = path("still.gltf");
  std::ofstream(still) << json;
  const Scene scene = loadScene(still);
  EXPECT_EQ(scene.nodeAnimation, nullptr);
  EXPECT_FALSE(SceneAnimation::of(scene).has_value());
  const std::vector<glm::vec3> corners = test::animatedBoxCorners();
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(scene.positions[i], corners[i] + glm::vec3(5, 5, 5)) << i;
}

TEST_F(NodeAnimationTest, BadChannelsNameTheFile) {
  test::AnimatedGltf missing;
  missing.translationNode = 9;
  const std::string missingFile = test::writeAnimatedGltf(path("missing.gltf"), missing);
  test::AnimatedGltf nan;
  nan.translationKey1Y = std::numeric_limits<float>::quiet_NaN();
  const std::string nanFile = test::writeAnimatedGltf(path("nan.gltf"), nan);
  for (const double timeout : {0.0, 30.0}) {
    ImportOptions options;
    options.timeoutSeconds = timeout;
    try {
      loadScene(missingFile, options);
      ADD_FAILURE() << "a channel of a missing node was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), missingFile) << e.what();
      // glTF names the node by index: Assimp itself refuses it.
      EXPECT_NE(std::string(e.what()).find("index 9 is out of bounds (3) for \"nodes\""), std::string::npos)
          << e.what();
    }
    try {
      loadScene(nanFile, options);
      ADD_FAILURE() << "a NaN key was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), nanFile);
      EXPECT_NE(std::string(e.what()).find("(node 'box') translation key 1 is not finite"), std::string::npos)
          << e.what();
    }
  }
}

// A pose that mirrors where time 0 does not would turn the fixed winding inside out: an error.
TEST(NodeAnimation, AMirroringPoseIsAnError) {
  NodeAnimation a;
  a.source = "mirror.gltf";
  a.nodes.push_back({"flip", NodeAnimation::kNone, 0, glm::dmat4(1.0)});
  NodeAnimation::Channel c;
  c.translation = {{0.0, glm::dvec3(0.0)}};
  c.rotation = {{0.0, glm::dquat(1.0, 0.0, 0.0, 0.0)}};
  c.scaling = {{0.0, glm::dvec3(1.0)}, {2.0, glm::dvec3(-1.0, 1.0, 1.0)}};
  a.channels.push_back(c);
  a.instances.push_back({0, 0, 1, 0});
  a.local = {glm::vec3(2.0f, 1.0f, 0.0f)};
  std::vector<glm::vec3> p(1);
  a.pose(0.5, p);
  EXPECT_EQ(p[0], glm::vec3(1.0f, 1.0f, 0.0f));  // scaled by 1 - 2 * 0.25 in x
  try {
    a.pose(1.5, p);
    ADD_FAILURE() << "a mirroring pose was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "mirror.gltf");
    EXPECT_NE(std::string(e.what()).find("node 'flip' is mirrored"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sombra

// Flythrough files, Catmull-Rom paths and orbits.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sombra/scene/camera_path.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

void expectInputError(const std::string& text, const std::string& problem) {
  const std::string path = writeFile("sombra_bad_path.csv", text);
  try {
    loadKeyframes(path);
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(CameraPath, ReadsKeyframesWithCommentsAndEitherSeparator) {
  const std::string path = writeFile("sombra_path.csv",
                                     "# x,y,z,vx,vy,vz,ux,uy,uz\n"
                                     "0,1,2, 0,0,-1, 0,1,0\n"
                                     "\n"
                                     "3 4 5 1 0 0 0 0 1\r\n");
  const std::vector<Keyframe> k = loadKeyframes(path);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0].position, glm::vec3(0, 1, 2));
  EXPECT_EQ(k[1].direction, glm::vec3(1, 0, 0));
  EXPECT_EQ(k[1].up, glm::vec3(0, 0, 1));
}

TEST(CameraPath, SavedKeyframesReadBackBitExact) {
  // Values without a short decimal form: the writer must keep every bit.
  const std::vector<Keyframe> saved = {
      {{0.1f, -2.0f / 3.0f, 1e-7f}, {1.0f / 3.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 1e-3f}},
      {{12345.678f, 3.0e5f, -0.0f}, {-0.7071068f, 0.2f, 0.7071068f}, {0.1f, 0.9f, 0.3f}},
  };
  const std::string path = (std::filesystem::temp_directory_path() / "sombra_saved_path.csv").string();
  saveKeyframes(path, saved);
  const std::vector<Keyframe> loaded = loadKeyframes(path);
  ASSERT_EQ(loaded.size(), saved.size());
  for (size_t i = 0; i < saved.size(); ++i) {
    EXPECT_EQ(loaded[i].position, saved[i].position) << i;
    EXPECT_EQ(loaded[i].direction, saved[i].direction) << i;
    EXPECT_EQ(loaded[i].up, saved[i].up) << i;
  }
  EXPECT_THROW(saveKeyframes("/nonexistent-dir/path.csv", saved), InputError);
}

TEST(CameraPath, RejectsBadFilesNamingTheLine) {
  expectInputError("0,1,2,0,0,-1,0,1\n", "line 1: expected");
  expectInputError("0,0,0,0,0,-1,0,1,0\n0,0,0,0,0,-1,0,1,zero\n", "line 2: 'zero' is not a number");
  expectInputError("nan,0,0,0,0,-1,0,1,0\n", "line 1: 'nan' is not a finite number");
  expectInputError("0,0,0,0,0,-1,0,1,1e39\n", "line 1: '1e39' overflows float");
  expectInputError("0,0,1e-45,0,0,-1,0,1,0\n", "line 1: '1e-45' underflows float");
  expectInputError("0,0,0,0,0,0,0,1,0\n", "line 1: the view vector is zero");
  expectInputError("0,0,0,0,2,0,0,1,0\n", "line 1: the up vector is zero or parallel");
  expectInputError("# only a comment\n", "no keyframes");
  EXPECT_THROW(loadKeyframes("/nonexistent/sombra/path.csv"), InputError);
}

TEST(CameraPath, CatmullRomPassesThroughEveryKeyframe) {
  const std::vector<Keyframe> k = {{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}},
                                   {{1, 2, 0}, {1, 0, -1}, {0, 1, 0}},
                                   {{3, 2, 1}, {1, 0, 0}, {0, 1, 0}},
                                   {{4, 0, 5}, {0, -1, 1}, {0, 1, 0}}};
  const std::vector<Camera> c = catmullRomPath(k, 10, 45.0f);  // 3 frames per segment
  ASSERT_EQ(c.size(), 10u);
  for (size_t i = 0; i < k.size(); ++i) {
    EXPECT_EQ(c[3 * i].position, k[i].position) << i;
    EXPECT_EQ(c[3 * i].direction, glm::normalize(k[i].direction)) << i;
  }
  for (const Camera& camera : c) {
    EXPECT_NEAR(glm::length(camera.direction), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(camera.direction, camera.up), 0.0f, 1e-5f);
    EXPECT_EQ(camera.fovYDegrees, 45.0f);
  }
  // Between keyframes 1 and 2, the uniform spline's midpoint: (-p0 + 9 p1 + 9 p2 - p3) / 16.
  const std::vector<Camera> mid = catmullRomPath(k, 7, 45.0f);  // 2 frames per segment
  const glm::vec3 expected = (-k[0].position + 9.0f * k[1].position + 9.0f * k[2].position - k[3].position) / 16.0f;
  EXPECT_NEAR(glm::length(mid[3].position - expected), 0.0f, 1e-5f) << mid[3].position.x << " " << expected.x;
}

TEST(CameraPath, OneKeyframeOrOneFrameStaysPut) {
  const std::vector<Keyframe> one = {{{1, 2, 3}, {0, 0, -2}, {0, 1, 0}}};
  for (const Camera& c : catmullRomPath(one, 4, 50.0f)) EXPECT_EQ(c.position, glm::vec3(1, 2, 3));
  const std::vector<Camera> single = catmullRomPath({one[0], {{5, 5, 5}, {1, 0, 0}, {0, 1, 0}}}, 1, 50.0f);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0].position, glm::vec3(1, 2, 3));
}

TEST(CameraPath, OrbitSeesTheWholeBoxFromAFixedDistance) {
  Bounds b;
  b.extend({-1, 0, -2});
  b.extend({3, 2, 2});
  const std::vector<Camera> c = orbitPath(b, 12, 60.0f);
  ASSERT_EQ(c.size(), 12u);
  const float radius = 0.5f * b.diagonal();
  for (const Camera& camera : c) {
    const glm::vec3 toCentre = b.center() - camera.position;
    EXPECT_NEAR(glm::length(glm::normalize(toCentre) - camera.direction), 0.0f, 1e-5f);
    // The bounding sphere lies within the vertical field of view.
    EXPECT_GE(glm::length(toCentre) * std::sin(glm::radians(30.0f)), radius * 0.999f);
    EXPECT_NEAR(glm::dot(camera.direction, camera.up), 0.0f, 1e-5f);
  }
  EXPECT_GT(glm::length(c[0].position - c[6].position), radius);
  EXPECT_THROW(orbitPath(Bounds{}, 3, 60.0f), std::invalid_argument);
}

}  // namespace
}  // namespace sombra

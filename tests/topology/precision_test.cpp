// analyzePrecision: float spacing at the largest coordinate against the shortest edge.
#include <gtest/gtest.h>

#include "sombra/scene/procedural.hpp"
#include "sombra/topology/precision.hpp"

namespace sombra {
namespace {

Scene triangleAt(const glm::vec3& origin, float size) {
  Scene s;
  s.positions = {origin, origin + glm::vec3(size, 0, 0), origin + glm::vec3(0, 0, 2 * size)};
  s.triangles = {{0, 1, 2}};
  s.meshes.push_back({"t", 0, 1, glm::vec3(1.0f)});
  return s;
}

TEST(Precision, NearTheOriginKeepsPrecision) {
  const CoordinatePrecision p = analyzePrecision(makeProceduralScene("default"));
  EXPECT_FALSE(p.losesPrecision) << p.stepsAcrossShortestEdge;
  EXPECT_GT(p.stepsAcrossShortestEdge, 1e4);
}

TEST(Precision, FarFromTheOriginLosesIt) {
  // At 2^20 the float spacing is 2^-3: a 0.25 edge spans 2 steps.
  const CoordinatePrecision p = analyzePrecision(triangleAt(glm::vec3(1048576.0f, 0, 0), 0.25f));
  EXPECT_EQ(p.largestCoordinate, 1048576.25f);
  EXPECT_EQ(p.spacing, 0.125f);
  EXPECT_EQ(p.shortestEdge, 0.25f);
  EXPECT_DOUBLE_EQ(p.stepsAcrossShortestEdge, 2.0);
  EXPECT_TRUE(p.losesPrecision);
  // The same triangle 2^10 times larger spans 2^11 steps.
  EXPECT_FALSE(analyzePrecision(triangleAt(glm::vec3(1048576.0f, 0, 0), 256.0f)).losesPrecision);
}

TEST(Precision, DegenerateAndEmpty) {
  Scene point = triangleAt(glm::vec3(5, 5, 5), 0.0f);
  const CoordinatePrecision p = analyzePrecision(point);
  EXPECT_EQ(p.shortestEdge, 0.0f);
  EXPECT_FALSE(p.losesPrecision);
  EXPECT_FALSE(analyzePrecision(Scene{}).losesPrecision);
}

}  // namespace
}  // namespace sombra

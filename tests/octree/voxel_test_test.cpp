// The conservative voxel test: a facing it proves for a box is the facing() of every float light
// sampled in that closed box (corners, faces, interior); children agree with single-box tests.
#include <random>

#include <gtest/gtest.h>

#include "sombra/octree/voxel_test.hpp"

namespace sombra {
namespace {

glm::vec4 randomPlane(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  return {u(rng), u(rng), u(rng), u(rng)};
}

// A plane through a random point of the box: the hard case.
glm::vec4 planeThrough(std::mt19937& rng, const VoxelBox& box) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const glm::vec4 n = randomPlane(rng);
  const glm::dvec3 p = box.center + glm::dvec3(u(rng), u(rng), u(rng)) * box.half * 1.5;
  return {n.x, n.y, n.z, static_cast<float>(-(n.x * p.x + n.y * p.y + n.z * p.z))};
}

std::vector<glm::vec4> samples(std::mt19937& rng, const VoxelBox& box) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::vec4> lights;
  const auto add = [&](glm::dvec3 t) {
    glm::vec3 f(box.center + t * box.half);
    for (int a = 0; a < 3; ++a) {  // keep the float inside the closed box
      if (f[a] < box.center[a] - box.half[a]) f[a] = std::nextafter(f[a], INFINITY);
      if (f[a] > box.center[a] + box.half[a]) f[a] = std::nextafter(f[a], -INFINITY);
    }
    lights.emplace_back(f, 1.0f);
  };
  for (int c = 0; c < 8; ++c) add(glm::dvec3((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1));
  for (int i = 0; i < 24; ++i) {
    glm::dvec3 t(u(rng), u(rng), u(rng));
    t[i % 3] = (i & 4) ? 1.0 : -1.0;
    add(t);
    add(glm::dvec3(u(rng), u(rng), u(rng)));
  }
  return lights;
}

TEST(VoxelTest, ProvenFacingHoldsEverywhereInTheBox) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  uint32_t proven = 0, potential = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const VoxelBox box{{u(rng), u(rng), u(rng)}, glm::dvec3(std::ldexp(1.0, -(trial % 24)))};
    const glm::vec4 plane = trial % 2 ? planeThrough(rng, box) : randomPlane(rng);
    const int f = provenFacing(plane, box);
    if (f == kPotential) {
      ++potential;
      continue;
    }
    ++proven;
    for (const glm::vec4& light : samples(rng, box))
      ASSERT_EQ(facing(plane, light), f) << "plane " << plane.x << " " << plane.y << " " << plane.z << " " << plane.w;
  }
  EXPECT_GT(proven, 5000u);
  EXPECT_GT(potential, 1000u);
}

TEST(VoxelTest, ZeroPlaneContributesNothing) {
  EXPECT_EQ(provenFacing(glm::vec4(0.0f), VoxelBox{{1.0, 2.0, 3.0}, {1.0, 1.0, 1.0}}), 0);
}

TEST(VoxelTest, PlaneThroughTheBoxIsPotential) {
  const VoxelBox box{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};
  EXPECT_EQ(provenFacing({1.0f, 0.0f, 0.0f, -1.0f}, box), kPotential);  // touches the face x = 1
  EXPECT_EQ(provenFacing({1.0f, 0.0f, 0.0f, -1.001f}, box), -1);
  EXPECT_EQ(provenFacing({1.0f, 0.0f, 0.0f, 1.001f}, box), 1);
}

TEST(VoxelTest, ChildrenAreAtLeastAsConservativeAsTheirOwnBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  EdgeAdjacency adj;
  adj.instanceFirstOpposite = {0};
  const uint32_t instances = 500;
  for (uint32_t i = 0; i < instances; ++i) {
    for (int s = 0; s < 2; ++s) {
      adj.trianglePlanes.push_back({u(rng), u(rng), u(rng), u(rng)});
      adj.oppositeTriangle.push_back(static_cast<uint32_t>(adj.trianglePlanes.size() - 1));
      adj.oppositeOrder.push_back(s ? 1 : -1);
    }
    adj.instanceEdge.push_back(i);
    adj.instanceFirstOpposite.push_back(2 * (i + 1));
  }
  const InstancePlanes planes(adj);
  const OctreeGeometry g(glm::dvec3(-2.0), glm::dvec3(2.0), 2);
  for (uint64_t node = 0; node < 9; ++node) {
    const VoxelBox parent = g.box(node);
    for (uint32_t i = 0; i < instances; ++i) {
      const auto classes = classifyChildren(planes.slots(i), planes.slotCount(), parent, g.margin());
      for (uint32_t slot = 0; slot < 8; ++slot) {
        VoxelBox child = g.box(OctreeGeometry::child(node, slot));
        child.half += g.margin();
        const int8_t single = classifyInstance(planes, i, child);
        if (classes[slot] != kPotential) {
          EXPECT_EQ(classes[slot], single) << "node " << node << " instance " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace sombra

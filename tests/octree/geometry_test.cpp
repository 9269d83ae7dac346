// Octree numbering (Eq. 7.2, 7.3, Alg. 13) and the lowest voxel of a light, boundaries included.
#include <gtest/gtest.h>

#include "sombra/octree/geometry.hpp"

namespace sombra {
namespace {

OctreeGeometry unitCube(uint32_t depth) { return OctreeGeometry(glm::dvec3(0.0), glm::dvec3(8.0), depth); }

TEST(OctreeGeometry, LevelOffsetsAndCounts) {
  EXPECT_EQ(OctreeGeometry::levelOffset(0), 0u);
  EXPECT_EQ(OctreeGeometry::levelOffset(1), 1u);
  EXPECT_EQ(OctreeGeometry::levelOffset(2), 9u);
  EXPECT_EQ(OctreeGeometry::levelOffset(3), 73u);
  EXPECT_EQ(unitCube(3).nodeCount(), 585u);
  EXPECT_EQ(unitCube(5).lowestLevelCount(), 32768u);
}

TEST(OctreeGeometry, ParentAndChildSlotInvertChild) {
  for (uint64_t node = 0; node < OctreeGeometry::levelOffset(4); ++node)
    for (uint32_t slot = 0; slot < 8; ++slot) {
      const uint64_t c = OctreeGeometry::child(node, slot);
      EXPECT_EQ(OctreeGeometry::parent(c), node);
      EXPECT_EQ(OctreeGeometry::childSlot(c), slot);
      EXPECT_EQ(OctreeGeometry::levelOf(c), OctreeGeometry::levelOf(node) + 1);
    }
}

TEST(OctreeGeometry, ChildBoxesTileTheParent) {
  const OctreeGeometry g = unitCube(3);
  for (uint64_t node : {uint64_t{0}, uint64_t{5}, uint64_t{40}}) {
    const VoxelBox parent = g.box(node);
    for (uint32_t slot = 0; slot < 8; ++slot) {
      const VoxelBox child = g.box(OctreeGeometry::child(node, slot));
      const glm::dvec3 side((slot & 1) ? 1.0 : -1.0, (slot & 2) ? 1.0 : -1.0, (slot & 4) ? 1.0 : -1.0);
      EXPECT_EQ(child.half, parent.half * 0.5);
      EXPECT_EQ(child.center, parent.center + side * parent.half * 0.5) << "node " << node << " slot " << slot;
    }
  }
}

TEST(OctreeGeometry, LowestVoxelFollowsAlgorithm13) {
  const OctreeGeometry g = unitCube(3);  // lowest voxels are unit cubes
  const uint64_t first = OctreeGeometry::levelOffset(3);
  EXPECT_EQ(g.lowestVoxel({0.5f, 0.5f, 0.5f}), first);
  EXPECT_EQ(g.lowestVoxel({1.5f, 0.5f, 0.5f}), first + 1);
  EXPECT_EQ(g.lowestVoxel({0.5f, 1.5f, 0.5f}), first + 2);
  EXPECT_EQ(g.lowestVoxel({0.5f, 0.5f, 1.5f}), first + 4);
  EXPECT_EQ(g.lowestVoxel({2.5f, 0.5f, 0.5f}), first + 8);
  EXPECT_EQ(g.lowestVoxel({7.5f, 7.5f, 7.5f}), first + 511);
  for (uint64_t node = first; node < g.nodeCount(); ++node)
    EXPECT_EQ(g.lowestVoxel(glm::vec3(g.box(node).center)), node);
}

TEST(OctreeGeometry, BoundariesAreHalfOpenAndTheRootIsClosed) {
  const OctreeGeometry g = unitCube(3);
  const uint64_t first = OctreeGeometry::levelOffset(3);
  EXPECT_EQ(g.lowestVoxel({1.0f, 0.0f, 0.0f}), first + 1);  // Eq. 7.1: [A, B)
  EXPECT_EQ(g.lowestVoxel({0.0f, 0.0f, 0.0f}), first);
  EXPECT_EQ(g.lowestVoxel({8.0f, 8.0f, 8.0f}), first + 511);  // max faces: last voxel
  EXPECT_EQ(g.lowestVoxel({8.0f, 0.5f, 0.5f}), g.lowestVoxel({7.5f, 0.5f, 0.5f}));
  EXPECT_FALSE(g.lowestVoxel({std::nextafter(8.0f, 9.0f), 1.0f, 1.0f}).has_value());
  EXPECT_FALSE(g.lowestVoxel({-1e-7f, 1.0f, 1.0f}).has_value());
  EXPECT_FALSE(g.lowestVoxel({NAN, 1.0f, 1.0f}).has_value());
}

TEST(OctreeGeometry, ScaledSceneBoxAroundItsCentre) {
  Bounds b;
  b.extend({-1.0f, 0.0f, 2.0f});
  b.extend({3.0f, 0.0f, 6.0f});  // flat in y
  const OctreeGeometry g(b, 2, 2.0f);
  EXPECT_EQ(g.rootMin(), glm::dvec3(-3.0, -0.5, 0.0));  // y widened to 1/8 of the widest half (4)
  EXPECT_EQ(g.rootMax(), glm::dvec3(5.0, 0.5, 8.0));
  EXPECT_GT(g.margin(), 0.0);
  EXPECT_LT(g.margin(), 1e-5);
}

}  // namespace
}  // namespace sombra

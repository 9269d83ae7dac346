// The compression variants store the same silhouettes: all-siblings, 8-bit masks, and masks with
// small groups moved down give identical traversal results, and masks need fewer stored IDs.
#include "octree/octree_test_support.hpp"

namespace sombra {
namespace {

TEST(OctreeCompression, VariantsGiveTheSameSilhouettes) {
  const auto p = test::prepare("random-spheres:8:segments=12");
  const Bounds bounds = p.scene.bounds();
  const Octree basic = buildOctree(p.adjacency, bounds, test::parameters(3, 1.0f, OctreeCompression::AllSiblings));
  const Octree masks = buildOctree(p.adjacency, bounds, test::parameters(3, 1.0f, OctreeCompression::Bitmask8));
  const Octree moved = buildOctree(p.adjacency, bounds, test::parameters(3, 1.0f, OctreeCompression::Bitmask8, 32));
  const OctreeExtractor a(basic, p.adjacency), b(masks, p.adjacency), c(moved, p.adjacency);
  for (const glm::vec4& light : test::testLights(masks, p.adjacency, 500, 500, 9)) {
    TraversalCounts ca, cb;
    const Silhouette sa = a.extract(light, &ca);
    EXPECT_TRUE(test::sameSilhouette(sa, b.extract(light, &cb), light));
    EXPECT_TRUE(test::sameSilhouette(sa, c.extract(light), light));
    EXPECT_EQ(ca.potential, cb.potential) << test::describe(light);  // the same PE, stored differently
  }
  EXPECT_LT(masks.storedIds(), basic.storedIds());
  EXPECT_GT(moved.storedIds(), masks.storedIds());
  EXPECT_LT(moved.groups.size(), masks.groups.size() + basic.groups.size());
}

TEST(OctreeCompression, EveryInstanceAtMostOnceOnAnyPath) {
  const auto p = test::prepare("default");
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), test::parameters(3, 1.0f));
  const OctreeExtractor extractor(octree, p.adjacency);
  const uint64_t first = OctreeGeometry::levelOffset(3);
  for (uint64_t node = first; node < octree.geometry.nodeCount(); node += 7) {
    TraversalCounts counts;
    const glm::vec4 light(glm::vec3(octree.geometry.box(node).center), 1.0f);
    extractor.extract(light, &counts);
    EXPECT_LE(counts.potential + counts.silhouette, octree.instanceCount) << "voxel " << node;
  }
}

}  // namespace
}  // namespace sombra

// A scene and its light moved far from the origin onto exactly representable floats keep their
// silhouette in the scene's local frame (local_frame.hpp): every edge's multiplicity is the same at
// 2^14, 2^17 and 2^20, and the same as at the origin but for edges whose faces are seen edge-on
// within rounding. In world coordinates float planes lose those bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>

#include "sombra/scene/local_frame.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/silhouette/silhouette.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra {
namespace {

Silhouette localSilhouette(const Scene& scene) {
  const LocalFrame frame = toLocalFrame(scene);
  return extractSilhouette(buildAdjacency(frame.scene), frame.scene.light);
}

TEST(SilhouetteTranslation, FarFromTheOriginTheSameEdges) {
  // The default scene 8 times larger on the 1/8 grid: exact after translation up to 2^20.
  Scene base = makeProceduralScene("default");
  const auto snap = [](const glm::vec3& p) { return glm::round(8.0f * p * 8.0f) / 8.0f; };
  for (glm::vec3& p : base.positions) p = snap(p);
  base.light = glm::vec4(snap(glm::vec3(base.light)), 1.0f);
  const Silhouette atOrigin = localSilhouette(base);
  ASSERT_GT(atOrigin.encoded.size(), 100u);
  Silhouette first;
  for (const float t : {16384.0f, 131072.0f, 1048576.0f}) {
    SCOPED_TRACE(t);
    Scene far = base;
    for (glm::vec3& p : far.positions) p += glm::vec3(t);
    far.light += glm::vec4(glm::vec3(t), 0.0f);
    const Silhouette moved = localSilhouette(far);
    if (first.encoded.empty()) {
      first = moved;
      std::vector<uint32_t> differing;
      std::set_symmetric_difference(moved.encoded.begin(), moved.encoded.end(), atOrigin.encoded.begin(),
                                    atOrigin.encoded.end(), std::back_inserter(differing));
      EXPECT_LE(differing.size() * 100, atOrigin.encoded.size()) << differing.size() << " edges differ";
      continue;
    }
    EXPECT_EQ(moved.bitsPerMultiplicity, first.bitsPerMultiplicity);
    EXPECT_TRUE(moved.encoded == first.encoded) << moved.encoded.size() << " against " << first.encoded.size();
  }
}

}  // namespace
}  // namespace sombra

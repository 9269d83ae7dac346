#include "sombra/octree/analyze.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace sombra {
namespace {

struct Sums {
  double potential = 0.0, silhouette = 0.0, potentialShare = 0.0, silhouetteShare = 0.0;
  uint64_t lightsWithSilhouette = 0;
  Sums operator+(const Sums& o) const {
    return {potential + o.potential, silhouette + o.silhouette, potentialShare + o.potentialShare,
            silhouetteShare + o.silhouetteShare, lightsWithSilhouette + o.lightsWithSilhouette};
  }
};

}  // namespace

OctreeAnalysis analyzeOctree(const OctreeExtractor& extractor) {
  const Octree& octree = extractor.octree();
  const uint64_t first = OctreeGeometry::levelOffset(octree.geometry.depth());
  const uint64_t voxels = octree.geometry.lowestLevelCount();
  const double instances = octree.instanceCount > 0 ? octree.instanceCount : 1.0;
  const Sums sums = tbb::parallel_reduce(
      tbb::blocked_range<uint64_t>(first, first + voxels, 64), Sums{},
      [&](const tbb::blocked_range<uint64_t>& range, Sums s) {
        for (uint64_t node = range.begin(); node != range.end(); ++node) {
          const glm::dvec3 centre = octree.geometry.box(node).center;
          TraversalCounts counts;
          extractor.extract(glm::vec4(glm::vec3(centre), 1.0f), &counts);
          s.potential += counts.potential;
          s.silhouette += counts.silhouette;
          s.potentialShare += counts.potential / instances;
          const uint32_t whole = counts.silhouette + counts.potentialSilhouette;
          if (whole > 0) {
            s.silhouetteShare += static_cast<double>(counts.silhouette) / whole;
            ++s.lightsWithSilhouette;
          }
        }
        return s;
      },
      [](const Sums& a, const Sums& b) { return a + b; });
  OctreeAnalysis analysis;
  analysis.voxels = voxels;
  analysis.potentialAverage = sums.potential / voxels;
  analysis.silhouetteAverage = sums.silhouette / voxels;
  analysis.potentialPercent = 100.0 * sums.potentialShare / voxels;
  analysis.silhouettePercent =
      sums.lightsWithSilhouette > 0 ? 100.0 * sums.silhouetteShare / sums.lightsWithSilhouette : 0.0;
  return analysis;
}

}  // namespace sombra

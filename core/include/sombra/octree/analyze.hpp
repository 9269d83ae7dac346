#pragma once
// Table 7.1's traversal columns: every lowest-level voxel centre taken as the light.
#include <cstdint>

#include "sombra/octree/traversal.hpp"

namespace sombra {

struct OctreeAnalysis {
  uint64_t voxels = 0;
  double potentialAverage = 0.0;    // Pot Avg: PE IDs tested per light
  double silhouetteAverage = 0.0;   // Sil Avg: SE IDs read per light
  double potentialPercent = 0.0;    // Pot %: PE as a share of all edge instances
  double silhouettePercent = 0.0;   // Sil %: SE as a share of the whole silhouette (lights with one)
};

// Parallel over voxels (oneTBB).
OctreeAnalysis analyzeOctree(const OctreeExtractor& extractor);

}  // namespace sombra

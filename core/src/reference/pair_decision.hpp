#pragma once
// Whether one triangle T occludes one sample, decided again where the tile kernels' float bounds
// could not tell: first in double with bounds, then exactly. The sample is where the ray
// origin + s direction meets the plane of its own triangle (a b c); T occludes it iff the sample
// and the light are strictly on opposite sides of T's plane and the segment between them (the
// ray from the sample, for a directional light) meets that plane inside the closed triangle T
// (tile_kernels.hpp).
#include <glm/glm.hpp>

namespace sombra {

struct PairInput {
  glm::vec3 origin, direction;  // the sample's ray
  glm::vec3 own[3];             // corners of the sample's triangle
  glm::vec3 occluder[3];        // corners of T (not collinear)
  glm::vec4 light;              // (x, y, z, 1): a point light; (x, y, z, 0): a directional one
};

enum class PairDecision { NotOccluding, Occluding, Undecided };

// Every sign from double arithmetic with a bound on its error (the sample's from sampleDouble());
// Undecided where a bound cannot tell.
PairDecision decidePairInDouble(const PairInput& pair);

// The same decision exactly: the exact referee's (FilteredSample::occludedBy).
bool decidePairExactly(const PairInput& pair);

}  // namespace sombra

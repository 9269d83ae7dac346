#include "silhouette_overlay.hpp"

#include <algorithm>
#include <cstdlib>

#include "sombra/shadow_volume/geometry.hpp"
#include "sombra/silhouette/encoding.hpp"

namespace sombra::cli::view {
namespace {

constexpr Rgb kVolumeSideColour{120, 160, 255};

}  // namespace

Rgb multiplicityColour(int multiplicity) {
  static constexpr Rgb kPositive[3] = {{255, 255, 0}, {255, 150, 0}, {255, 0, 255}};
  static constexpr Rgb kNegative[3] = {{0, 255, 255}, {0, 120, 255}, {160, 0, 255}};
  const int shade = std::min(std::abs(multiplicity), 3) - 1;
  return multiplicity > 0 ? kPositive[shade] : kNegative[shade];
}

SilhouetteOverlay::SilhouetteOverlay(const Scene& scene)
    : adjacency_(buildAdjacency(scene)), extractor_(std::make_unique<SilhouetteExtractor>(adjacency_)) {}

void SilhouetteOverlay::drawEdges(Image& image, const ViewProjection& projection, const glm::vec4& light) {
  const Silhouette& silhouette = extractor_->extract(light);
  const uint32_t bpm = silhouette.bitsPerMultiplicity;
  for (const uint32_t encoded : silhouette.encoded) {
    const uint32_t edge = adjacency_.instanceEdge[decodeInstance(encoded, bpm)];
    const auto segment =
        projection.projectSegment(adjacency_.vertices[adjacency_.edgeA[edge]], adjacency_.vertices[adjacency_.edgeB[edge]]);
    if (segment) drawLine(image, (*segment)[0], (*segment)[1], multiplicityColour(decodeMultiplicity(encoded, bpm)));
  }
}

void SilhouetteOverlay::drawVolumeSides(Image& image, const ViewProjection& projection, const glm::vec4& light) {
  const ShadowVolumeGeometry volume = buildShadowVolume(adjacency_, extractor_->extract(light), light, false);
  // Each quad is two triangles sharing a diagonal; drawing every triangle edge shows the quads
  // with their diagonals, which also tells a point light's quads from a directional light's triangles.
  for (const HomogeneousTriangle& t : volume.sides)
    for (int e = 0; e < 3; ++e) {
      const auto segment = projection.projectSegment(t[e], t[(e + 1) % 3]);
      if (segment) drawLine(image, (*segment)[0], (*segment)[1], kVolumeSideColour);
    }
}

}  // namespace sombra::cli::view

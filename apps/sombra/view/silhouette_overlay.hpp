#pragma once
// The silhouette towards the light, its edges drawn over the view coloured by multiplicity, and
// the shadow-volume sides extruded from it as wireframe: both from core's CPU extraction (the
// ReferenceEdge algorithm the GPU methods match).
#include <memory>

#include <glm/glm.hpp>

#include "projection.hpp"
#include "sombra/scene/scene.hpp"
#include "sombra/silhouette/extractor.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::cli::view {

// The colour of an edge A->B of multiplicity m (never 0): warm for m > 0, cool for m < 0, one
// shade per |m| up to 3 (more take the |m| = 3 shade).
Rgb multiplicityColour(int multiplicity);

class SilhouetteOverlay {
 public:
  // Builds the scene's adjacency (the scene must outlive the overlay).
  explicit SilhouetteOverlay(const Scene& scene);

  // Every silhouette edge towards `light`, in its multiplicity's colour.
  void drawEdges(Image& image, const ViewProjection& projection, const glm::vec4& light);
  // The outline of every side quad of the shadow volumes towards `light` (grey-blue).
  void drawVolumeSides(Image& image, const ViewProjection& projection, const glm::vec4& light);

 private:
  EdgeAdjacency adjacency_;
  std::unique_ptr<SilhouetteExtractor> extractor_;
};

}  // namespace sombra::cli::view

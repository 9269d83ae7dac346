#include "sombra/shadow_volume/analyze.hpp"

namespace sombra {

ShadowVolumeReport analyzeShadowVolume(const ShadowVolumeGeometry& volume) {
  ShadowVolumeReport r;
  r.sideTriangles = volume.sides.size();
  r.lightCapTriangles = volume.lightCaps.size();
  r.darkCapTriangles = volume.darkCaps.size();
  r.bytes = (r.sideTriangles + r.lightCapTriangles + r.darkCapTriangles) * sizeof(HomogeneousTriangle);
  return r;
}

}  // namespace sombra

#include "view_state.hpp"

namespace sombra::cli::view {

const char* overlayName(Overlay overlay) {
  switch (overlay) {
    case Overlay::Silhouette: return "silhouette";
    case Overlay::VolumeSides: return "volume";
    case Overlay::Difference: return "difference";
    case Overlay::Octree: return "octree";
    case Overlay::CubeFaces: return "faces";
    case Overlay::Count: break;
  }
  return "";
}

const char* overlayMethod(Overlay overlay) {
  switch (overlay) {
    case Overlay::Octree: return "hssv";
    case Overlay::CubeFaces: return "cube";
    default: return "";
  }
}

}  // namespace sombra::cli::view

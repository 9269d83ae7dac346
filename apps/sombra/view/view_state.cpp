#include "view_state.hpp"

namespace sombra::cli::view {

const char* overlayName(Overlay overlay) {
  switch (overlay) {
    case Overlay::Silhouette: return "silhouette";
    case Overlay::VolumeSides: return "volume";
    case Overlay::Difference: return "difference";
    case Overlay::Count: break;
  }
  return "";
}

}  // namespace sombra::cli::view

#pragma once
// What the viewer shows and the panel edits: the method and its options, the light, the
// overlays, the camera mode, an animated scene's time.
#include <array>
#include <cstddef>
#include <map>
#include <string>

#include <glm/glm.hpp>

#include "camera_control.hpp"
#include "sombra/gpu/methods.hpp"

namespace sombra::cli::view {

enum class Overlay : size_t { Silhouette, VolumeSides, Difference, Octree, CubeFaces, Count };
// "silhouette", "volume", "difference", "octree", "faces": the names --overlay takes.
const char* overlayName(Overlay overlay);
// The method an overlay shows the data structures of ("hssv", "cube"); "" for any method.
const char* overlayMethod(Overlay overlay);

struct ViewState {
  std::string method;
  std::map<gpu::MethodOption, std::string> values;  // options with a value, as the CLI spells them
  glm::vec4 light{0.0f};
  std::array<bool, size_t(Overlay::Count)> overlays{};
  bool showPanel = true;
  bool animated = false;  // the scene moves (sombra/scene/animation.hpp): time and playing apply
  bool playing = false;   // the time advances frame by frame
  double time = 0.0;      // seconds into the scene's motion

  // Any overlay shown: each is drawn on the CPU over a frame read back to host memory.
  bool anyOverlay() const {
    for (size_t o = 0; o < size_t(Overlay::Count); ++o)
      if (overlay(Overlay(o))) return true;
    return false;
  }

  // On, and for a method-specific overlay, that method is the one shown.
  bool overlay(Overlay o) const {
    return overlays[size_t(o)] && (!*overlayMethod(o) || method == overlayMethod(o));
  }
};

}  // namespace sombra::cli::view

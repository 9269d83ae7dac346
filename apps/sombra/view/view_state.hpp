#pragma once
// What the viewer shows and the panel edits: the method and its options, the light, the
// overlays, the camera mode.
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

  // On, and for a method-specific overlay, that method is the one shown.
  bool overlay(Overlay o) const {
    return overlays[size_t(o)] && (!*overlayMethod(o) || method == overlayMethod(o));
  }
};

}  // namespace sombra::cli::view

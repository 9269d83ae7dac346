#pragma once
// `sombra view`: a window on the renderer, presenting each frame of the method picked with the
// overlays on, the panel over it, a camera to fly or orbit and the light to drag.
#include <cstdint>
#include <string>

#include "sombra/gpu/renderer.hpp"
#include "sombra/scene/scene.hpp"
#include "view_state.hpp"

namespace sombra::cli::view {

struct ViewerOptions {
  ViewState state;            // the method, its options, the light and overlays to start with
  gpu::DeviceOptions device;  // the renderer's
  uint32_t width = 512, height = 384;
  std::string flythrough;     // keyframes to play, looping (empty: none)
  uint32_t pathFrames = 120;  // frames along the flythrough
  std::string record;         // keyframes added with K go to this file (empty: off)
  std::string screenshot;     // PNG written after `frames` frames, and by F12
  uint32_t frames = 0;        // > 0: render that many frames, then exit
};

// Runs until the window closes or `frames` frames were presented. Throws std::runtime_error
// naming the problem when no window can be opened (no display), InputError for bad options.
void runViewer(Scene scene, const ViewerOptions& options);

}  // namespace sombra::cli::view

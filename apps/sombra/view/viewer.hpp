#pragma once
// `sombra view`: a window on the renderer, presenting each frame of the method picked with the
// overlays on, the panel over it, a camera to fly or orbit and the light to drag.
#include <cstdint>
#include <string>

#include <optional>

#include "presenter.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/scene/scene.hpp"
#include "view_state.hpp"

namespace sombra::cli::view {

struct ViewerOptions {
  ViewState state;          // the method, its options, the light, overlays and time to start with
  PresenterOptions device;  // the one device, presenting and rendering
  uint32_t width = 512, height = 384;
  std::string flythrough;     // keyframes to play, looping (empty: none)
  uint32_t pathFrames = 120;  // frames along the flythrough
  std::string record;         // keyframes added with K go to this file (empty: off)
  std::string screenshot;     // PNG written after `frames` frames, and by F12
  uint32_t frames = 0;        // > 0: render that many frames, then exit
  // The scene's motion over its rest positions (the scene comes at state.time); none: it stays.
  std::optional<SceneAnimation> animation;
  double frameTime = 0.0;  // seconds of motion per frame while playing; 0: the wall clock's
};

// Runs until the window closes or `frames` frames were presented, then prints how the frames
// reached the window ("view: N frames: D recorded on the device, R read back to host memory, U
// uploaded from it"). A Vulkan method's frame without overlays stays on the device (D); the CPU's
// overlays draw over a frame read back (R, U); rt-cpu's frames are made on the CPU (U). Throws
// std::runtime_error naming the problem when no window can be opened (no display) and when the
// validation layer (PresenterOptions::validation) reported errors, InputError for bad options.
void runViewer(Scene scene, const ViewerOptions& options);

}  // namespace sombra::cli::view

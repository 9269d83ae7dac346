#pragma once
// The viewer's Dear ImGui panel: the method picker (every method, those this device cannot run
// greyed with the missing feature named), the method's options, the light, the camera mode, the
// overlays, the stage times as live graphs and the memory of the frame.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "camera_control.hpp"
#include "stage_history.hpp"
#include "view_state.hpp"

namespace sombra::cli::view {

struct PanelInfo {
  std::string device;
  // Per method of gpu::methodTraits(), the device features it lacks.
  std::map<std::string, std::vector<std::string>> missingFeatures;
  const StageHistory* stages = nullptr;
  std::map<std::string, uint64_t> memoryBytes;
  uint64_t differingPixels = 0;  // with the difference overlay on
  std::string octreePath;        // with the octree overlay on: the light's voxel or why there is none
  std::string cubeFaces;         // with the faces overlay on: the faces cube draws
  std::string error;             // the last method change that failed
  std::string recordPath;        // empty: recording keyframes is off
  size_t recordedKeyframes = 0;
  bool playing = false;          // a flythrough drives the camera
  std::string framePath;         // how the frame reaches the window (on the GPU, or through host memory)
};

struct PanelActions {
  bool methodChanged = false;  // the method or one of its options
  bool addKeyframe = false;
  bool screenshot = false;
};

// Draws the panel and applies its edits to `state` and `camera`.
PanelActions drawPanel(ViewState& state, CameraControl& camera, const PanelInfo& info);

}  // namespace sombra::cli::view

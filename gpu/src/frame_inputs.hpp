#pragma once
// What a method gets each frame: everything that may change between frames (view, lights) comes
// here, never through the method's constructor, so a moving light or camera needs no rebuild.
#include <cstdint>
#include <map>
#include <string>

#include <glm/glm.hpp>
#include <vulkan/vulkan.hpp>

#include "stage_timer.hpp"
#include "view.hpp"

namespace sombra::gpu {

// Frames in flight: a slot's fence, command buffer, query pool and per-frame uploads are reused
// this many frames later, once the slot's previous frame has completed.
inline constexpr uint32_t kFramesInFlight = 3;

// One light's pass of one frame. Methods record their stages for `light` into `cmd` and write its
// mask layer `lightIndex`; each stage ends with mark().
struct FrameInputs {
  vk::CommandBuffer cmd;
  uint32_t slot = 0;  // < kFramesInFlight
  StageTimer& timer;
  const ViewConstants& view;
  glm::vec4 light{0.0f};  // homogeneous: w > 0 point light at xyz / w, w = 0 directional towards xyz
  glm::vec4 worldLight{0.0f};  // the same light as given, before its move into the local frame
  uint32_t lightIndex = 0;  // < GBufferTargets::lightCount
  // What the method counts in this frame (e.g. shadow-map layers drawn), added to over the lights;
  // PathTimes::frameCounts holds the means per frame.
  std::map<std::string, double>& counts;

  void mark(const char* stage) const { timer.mark(cmd, slot, stage); }
};

}  // namespace sombra::gpu

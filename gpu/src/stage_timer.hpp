#pragma once
// GPU stage times from timestamp queries, one query pool per frame slot of the ring, so that a
// frame's results are read only once its slot comes round again (its fence has signalled) and
// reading never stalls the GPU. Each pass orders itself after what it reads with its own
// barriers. A frame is timed in one of two ways (FrameTiming):
// - PerStage: a timestamp after every stage, each followed by an execution barrier, without
//   which lavapipe charges a stage's work to the stage before (rt's rays to the G-buffer). The
//   barriers serialize the stages, so their sum ("total") can exceed the frame's own time.
// - WholeFrame: one timestamp at the frame's start and one at its end ("total_frame"), nothing
//   between the stages, so the frame runs as it would untimed.
// A disabled timer records nothing, and the results are the same (the validated tests run every
// way, so no pass relies on the timer's barriers).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "context.hpp"

namespace sombra::gpu {

enum class FrameTiming { PerStage, WholeFrame };

class StageTimer {
 public:
  StageTimer(const Context& context, uint32_t slots, bool enabled);

  // Frame index of a warm-up frame, whose times are not kept.
  static constexpr uint32_t kWarmup = UINT32_MAX;

  // Resets the slot's pool and writes the start timestamp; the slot's times will be added to
  // those of measured frame `frame` (several submissions may share one frame index: repeats).
  void begin(vk::CommandBuffer cmd, uint32_t slot, uint32_t frame, FrameTiming timing = FrameTiming::PerStage);
  // PerStage: writes a timestamp after all previous commands, the time since the previous mark
  // being `stage`'s. A frame holds at most kMaxStages marks (stages of every light together).
  // WholeFrame: nothing.
  void mark(vk::CommandBuffer cmd, uint32_t slot, const std::string& stage);
  // After the frame's last stage. WholeFrame: writes the end timestamp after all previous
  // commands, the time since begin() being stage::kTotalFrame's. PerStage: nothing.
  void end(vk::CommandBuffer cmd, uint32_t slot);
  // The marks that follow, until the next call, are also light `light`'s (stage::shadowOfLight);
  // kNoLight: of no light.
  static constexpr uint32_t kNoLight = UINT32_MAX;
  void attribute(uint32_t slot, uint32_t light) { slots_[slot].light = light; }
  // Adds the slot's results to the sums; its last frame must have completed.
  void collect(uint32_t slot);
  // Forgets what begin() and mark() recorded for the slot, whose commands will not be submitted.
  void abandon(uint32_t slot) { slots_[slot].frame = kWarmup; }

  // Mean ms of each stage, "total" over all stages (PerStage) and "total_frame" (WholeFrame),
  // each over the collected submissions of one frame index timed that way (empty if it has none).
  std::map<std::string, double> frameMeansMs(uint32_t frame) const;
  // Drops the sums of one frame index (frame-by-frame sessions keep only the latest).
  void forget(uint32_t frame) { frames_.erase(frame); }

 private:
  static constexpr uint32_t kMaxStages = 1023;
  struct Slot {
    vk::raii::QueryPool pool{nullptr};
    std::vector<std::string> stages;
    std::vector<uint32_t> stageLights;  // per stage, the light it is attributed to or kNoLight
    uint32_t light = kNoLight;
    uint32_t frame = kWarmup;
    FrameTiming timing = FrameTiming::PerStage;
  };
  struct Sums {
    std::map<std::string, double> ms;
    uint32_t submissions = 0;
  };
  // Apart by FrameTiming: each quantity is a mean over the submissions timed the one way.
  using TimingSums = std::array<Sums, 2>;
  static std::map<std::string, double> means(const TimingSums& sums);
  const Context& context_;
  bool enabled_;
  std::vector<Slot> slots_;
  std::map<uint32_t, TimingSums> frames_;
};

}  // namespace sombra::gpu

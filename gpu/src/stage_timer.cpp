#include "stage_timer.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "sombra/gpu/input_names.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

// Execution only (no memory access): it orders, it makes nothing visible.
void orderAfterTimestamp(vk::CommandBuffer cmd) {
  memoryBarrier(cmd, vk::PipelineStageFlagBits2::eAllCommands, {}, vk::PipelineStageFlagBits2::eAllCommands, {});
}

}  // namespace

Timing parseTiming(const std::string& spelling) {
  for (const Timing timing : {Timing::Off, Timing::Stages, Timing::Frame, Timing::Both})
    if (spelling == toString(timing)) return timing;
  throw InputError(input::kTiming, fmt::format("'{}' is not off, stages, frame or both", spelling));
}

const char* toString(Timing timing) {
  switch (timing) {
    case Timing::Off: return "off";
    case Timing::Stages: return "stages";
    case Timing::Frame: return "frame";
    case Timing::Both: return "both";
  }
  return "?";
}

StageTimer::StageTimer(const Context& context, uint32_t slots, bool enabled)
    : context_(context), enabled_(enabled), slots_(slots) {
  if (!enabled_) return;
  for (Slot& slot : slots_)
    slot.pool = vk::raii::QueryPool(context.device(),
                                    vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, kMaxStages + 1));
}

void StageTimer::begin(vk::CommandBuffer cmd, uint32_t slot, uint32_t frame, FrameTiming timing) {
  if (!enabled_) return;
  Slot& s = slots_[slot];
  s.stages.clear();
  s.stageLights.clear();
  s.light = kNoLight;
  s.frame = frame;
  s.timing = timing;
  cmd.resetQueryPool(*s.pool, 0, kMaxStages + 1);
  cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *s.pool, 0);
  if (timing == FrameTiming::PerStage) orderAfterTimestamp(cmd);
}

void StageTimer::end(vk::CommandBuffer cmd, uint32_t slot) {
  if (!enabled_) return;
  Slot& s = slots_[slot];
  if (s.timing != FrameTiming::WholeFrame) return;
  s.stages.push_back(stage::kTotalFrame);
  s.stageLights.push_back(kNoLight);
  cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *s.pool, 1);
}

void StageTimer::mark(vk::CommandBuffer cmd, uint32_t slot, const std::string& stage) {
  if (!enabled_) return;
  Slot& s = slots_[slot];
  if (s.timing == FrameTiming::WholeFrame) return;
  if (s.stages.size() == kMaxStages)
    throw std::runtime_error(fmt::format("more than {} timed stages in one frame (stage {})", kMaxStages, stage));
  s.stages.push_back(stage);
  s.stageLights.push_back(s.light);
  cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *s.pool, uint32_t(s.stages.size()));
  orderAfterTimestamp(cmd);
}

void StageTimer::collect(uint32_t slot) {
  if (!enabled_) return;
  Slot& s = slots_[slot];
  if (s.frame == kWarmup || s.stages.empty()) return;
  const uint32_t count = uint32_t(s.stages.size()) + 1;
  const auto [result, ticks] = s.pool.getResults<uint64_t>(0, count, count * sizeof(uint64_t), sizeof(uint64_t),
                                                           vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (result != vk::Result::eSuccess) throw std::runtime_error("timestamp queries not available");
  const double msPerTick = double(context_.timestampPeriodNs()) * 1e-6;
  Sums& sums = frames_[s.frame][static_cast<size_t>(s.timing)];
  for (size_t i = 0; i < s.stages.size(); ++i) {
    const double ms = double(ticks[i + 1] - ticks[i]) * msPerTick;
    sums.ms[s.stages[i]] += ms;
    if (s.stageLights[i] != kNoLight) sums.ms[stage::shadowOfLight(s.stageLights[i])] += ms;
  }
  if (s.timing == FrameTiming::PerStage) sums.ms[stage::kTotal] += double(ticks.back() - ticks.front()) * msPerTick;
  ++sums.submissions;
  s.frame = kWarmup;
}

std::map<std::string, double> StageTimer::means(const TimingSums& sums) {
  std::map<std::string, double> means;
  for (const Sums& timing : sums)
    for (const auto& [stage, sum] : timing.ms) means[stage] = sum / timing.submissions;
  return means;
}

std::map<std::string, double> StageTimer::frameMeansMs(uint32_t frame) const {
  const auto found = frames_.find(frame);
  return found == frames_.end() ? std::map<std::string, double>{} : means(found->second);
}

}  // namespace sombra::gpu

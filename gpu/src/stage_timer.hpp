#pragma once
// GPU stage times from timestamp queries, one query pool per frame slot of the ring, so that a
// frame's results are read only once its slot comes round again (its fence has signalled) and
// reading never stalls the GPU.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "context.hpp"

namespace sombra::gpu {

class StageTimer {
 public:
  StageTimer(const Context& context, uint32_t slots);

  // Resets the slot's pool and writes the start timestamp; `measured` says whether this frame's
  // times count (warm-up frames do not).
  void begin(vk::CommandBuffer cmd, uint32_t slot, bool measured);
  // Writes a timestamp after all previous commands: the time since the previous mark is `stage`'s.
  void mark(vk::CommandBuffer cmd, uint32_t slot, const std::string& stage);
  // Adds the slot's results to the sums; its last frame must have completed.
  void collect(uint32_t slot);

  // Mean ms per measured frame of each stage, and "total" over all stages.
  std::map<std::string, double> meansMs() const;

 private:
  static constexpr uint32_t kMaxStages = 16;
  struct Slot {
    vk::raii::QueryPool pool{nullptr};
    std::vector<std::string> stages;
    bool measured = false;
  };
  const Context& context_;
  std::vector<Slot> slots_;
  std::map<std::string, double> sumsMs_;
  uint32_t frames_ = 0;
};

}  // namespace sombra::gpu

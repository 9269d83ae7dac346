#pragma once
// The last frames' time of every stage, for the panel's live graphs.
#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace sombra::cli::view {

class StageHistory {
 public:
  explicit StageHistory(size_t frames) : frames_(frames) {}

  // Appends one frame; a stage the frame lacks gets 0 (it did not run), a new stage starts with
  // zeros so that every series covers the same frames.
  void add(const std::map<std::string, double>& stageMs) {
    for (const auto& [stage, ms] : stageMs)
      if (!series_.count(stage)) series_[stage] = std::vector<float>(count_, 0.0f);
    for (auto& [stage, values] : series_) {
      const auto found = stageMs.find(stage);
      values.push_back(found == stageMs.end() ? 0.0f : float(found->second));
      if (values.size() > frames_) values.erase(values.begin());
    }
    count_ = std::min(count_ + 1, frames_);
  }
  void clear() {
    series_.clear();
    count_ = 0;
  }
  const std::map<std::string, std::vector<float>>& series() const { return series_; }

 private:
  size_t frames_;
  size_t count_ = 0;
  std::map<std::string, std::vector<float>> series_;
};

}  // namespace sombra::cli::view

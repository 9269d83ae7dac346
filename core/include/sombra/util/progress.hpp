#pragma once
// Progress of long work (octree builds, benchmarks, big renders) on the terminal.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

namespace sombra {

// Prints "label  42% [=====     ] 1.2 s" on stderr, redrawn at most 10 times a second, only when
// stderr is a terminal (scripts and CI logs stay clean) and `shown`. advance() may be called from
// any thread.
class Progress {
 public:
  Progress(std::string label, uint64_t total, bool shown = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(uint64_t amount = 1);
  void finish();

 private:
  void draw(uint64_t done, bool last);

  std::string label_;
  uint64_t total_;
  std::atomic<uint64_t> done_{0};
  std::atomic<int64_t> lastDrawNs_{0};
  std::atomic<bool> finished_{false};
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sombra

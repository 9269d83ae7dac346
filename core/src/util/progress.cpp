#include "sombra/util/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/core.h>

namespace sombra {

Progress::Progress(std::string label, uint64_t total, bool shown)
    : label_(std::move(label)), total_(std::max<uint64_t>(total, 1)), enabled_(shown && isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::advance(uint64_t amount) {
  const uint64_t done = done_.fetch_add(amount, std::memory_order_relaxed) + amount;
  if (!enabled_) return;
  const int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
  int64_t last = lastDrawNs_.load(std::memory_order_relaxed);
  if (now - last < 100'000'000) return;
  if (lastDrawNs_.compare_exchange_strong(last, now)) draw(done, false);
}

void Progress::finish() {
  if (finished_.exchange(true) || !enabled_) return;
  draw(done_.load(), true);
}

void Progress::draw(uint64_t done, bool last) {
  const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
  const int width = 30, filled = static_cast<int>(fraction * width);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  fmt::print(stderr, "\r{} {:3.0f}% [{}{}] {:.1f} s{}", label_, fraction * 100.0, std::string(filled, '='),
             std::string(width - filled, ' '), seconds, last ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace sombra

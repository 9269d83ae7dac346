#pragma once
// FNV-1a over 64-bit words (the tail zero-padded): every step is a bijection of the state, so
// changing any one word always changes the result; fast enough for multi-GB cache payloads.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace sombra {

class Fnv1a64 {
 public:
  void add(const void* data, size_t size) {
    const auto* bytes = static_cast<const uint8_t*>(data);
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
      uint64_t word;
      std::memcpy(&word, bytes + i, 8);
      mix(word);
    }
    if (i < size) {
      uint64_t word = 0;
      std::memcpy(&word, bytes + i, size - i);
      mix(word);
    }
    mix(size);
  }
  template <class T>
  void addValue(const T& value) {
    add(&value, sizeof value);
  }
  uint64_t value() const { return state_; }

 private:
  void mix(uint64_t word) { state_ = (state_ ^ word) * 0x100000001b3ull; }
  uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace sombra

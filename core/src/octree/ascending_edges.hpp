#pragma once
// Collects (instance, multiplicity) pairs in any order and emits them as Alg. 14 values in
// ascending instance order: a multiplicity byte per instance (0: absent) plus a dirty byte per
// chunk of 64 instances. Adding is two plain byte stores, with no read-modify-write that
// neighbouring IDs would serialize on (as a bitmap's word would); draining scans only the dirty
// chunks, clearing them. Every instance may be added at most once, with multiplicity 0 allowed
// (it adds nothing).
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sombra/silhouette/encoding.hpp"

namespace sombra {

class AscendingEdges {
 public:
  static constexpr uint32_t kChunk = 64;

  void reset(uint32_t instanceCount) {
    capacity_ = instanceCount;
    dirty_.assign((size_t{instanceCount} + kChunk - 1) / kChunk, 0);
    multiplicities_.assign(dirty_.size() * kChunk, 0);  // whole chunks: drains read them whole
  }
  // Adding instance i with multiplicity m is two plain byte stores, multiplicities[i] = m and
  // dirty[i / kChunk] = 1, through raw pointers that a hot loop keeps in registers (the set
  // itself is usually thread_local, whose every access the compiler would otherwise recompute).
  struct Writer {
    int8_t* multiplicities;
    uint8_t* dirty;
  };
  Writer writer() { return {multiplicities_.data(), dirty_.data()}; }

  // Writes the encoded edges in ascending instance order to out (room for every added edge),
  // clears the set and returns how many. A chunk's non-zero bytes are gathered into a 64-bit mask
  // first (eight bytes at a time: the high bit of each non-zero byte, moved to one bit each), so
  // that the loop over its edges is one branch per chunk, not per eight bytes.
  size_t drain(uint32_t* out, uint32_t bpm) {
    constexpr uint64_t kLow7 = 0x7F7F7F7F7F7F7F7Full, kHigh = 0x8080808080808080ull;
    constexpr uint64_t kGatherHighBits = 0x0102040810204080ull;  // bit 8j -> bit 56 + j
    uint32_t* const begin = out;
    for (size_t c = 0; c < dirty_.size(); ++c) {
      if (!dirty_[c]) continue;
      dirty_[c] = 0;
      int8_t* chunk = multiplicities_.data() + c * kChunk;
      uint64_t edges = 0;
      for (uint32_t w = 0; w < kChunk; w += 8) {
        uint64_t bytes;
        std::memcpy(&bytes, chunk + w, 8);
        const uint64_t high = (((bytes & kLow7) + kLow7) | bytes) & kHigh;
        edges |= ((high >> 7) * kGatherHighBits >> 56) << w;
      }
      for (; edges; edges &= edges - 1) {
        const uint32_t k = static_cast<uint32_t>(std::countr_zero(edges));
        *out++ = encodeEdge(static_cast<uint32_t>(c * kChunk + k), chunk[k], bpm);
      }
      std::memset(chunk, 0, kChunk);
    }
    return static_cast<size_t>(out - begin);
  }

  uint32_t capacity() const { return capacity_; }
  size_t chunkCount() const { return dirty_.size(); }
  int8_t* multiplicities() { return multiplicities_.data(); }
  uint8_t* dirty() { return dirty_.data(); }

 private:
  uint32_t capacity_ = 0;
  std::vector<int8_t> multiplicities_;
  std::vector<uint8_t> dirty_;
};

}  // namespace sombra

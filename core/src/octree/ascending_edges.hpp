#pragma once
// Collects (instance, multiplicity) pairs in any order and emits them as Alg. 14 values in
// ascending instance order: a multiplicity byte per instance (0: absent). Adding is one plain
// byte store, with no read-modify-write that neighbouring IDs would serialize on (as a bitmap's
// word would) and no mark of where it went: draining scans every byte, eight (scalar) or a vector
// at a time, and clears those it found set. The scan reads one byte per instance where brute force
// reads the instance's planes (16 bytes per slot), and the silhouettes of the scenes here touch
// nearly every chunk of 64 instances anyway (Conference: 96 k edges over 6.9 k chunks), so marking
// chunks dirty cost a second store per edge for no scan saved. Every instance may be added at most
// once, with multiplicity 0 allowed (it adds nothing).
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sombra/silhouette/encoding.hpp"

namespace sombra {

class AscendingEdges {
 public:
  // The bytes are allocated in whole blocks of this many, so that drains read whole vectors.
  static constexpr uint32_t kBlock = 64;

  void reset(uint32_t instanceCount) {
    capacity_ = instanceCount;
    multiplicities_.assign((size_t{instanceCount} + kBlock - 1) / kBlock * kBlock, 0);
  }

  // Adding instance i with multiplicity m is the byte store multiplicities()[i] = m, through a raw
  // pointer that a hot loop keeps in a register (the set itself is usually thread_local, whose
  // every access the compiler would otherwise recompute).
  int8_t* multiplicities() { return multiplicities_.data(); }
  size_t blockCount() const { return multiplicities_.size() / kBlock; }

  // Writes the encoded edges in ascending instance order to out (room for every added edge),
  // clears the set and returns how many. Eight bytes at a time: the non-zero bytes of a block of
  // 64 are gathered into a 64-bit mask first (the high bit of each non-zero byte, moved to one bit
  // each), so that the loop over its edges is one branch per block, not per eight bytes.
  size_t drain(uint32_t* out, uint32_t bpm) {
    constexpr uint64_t kLow7 = 0x7F7F7F7F7F7F7F7Full, kHigh = 0x8080808080808080ull;
    constexpr uint64_t kGatherHighBits = 0x0102040810204080ull;  // bit 8j -> bit 56 + j
    uint32_t* const begin = out;
    for (size_t b = 0; b < blockCount(); ++b) {
      int8_t* block = multiplicities_.data() + b * kBlock;
      uint64_t edges = 0;
      for (uint32_t w = 0; w < kBlock; w += 8) {
        uint64_t bytes;
        std::memcpy(&bytes, block + w, 8);
        const uint64_t high = (((bytes & kLow7) + kLow7) | bytes) & kHigh;
        edges |= ((high >> 7) * kGatherHighBits >> 56) << w;
      }
      if (edges == 0) continue;
      for (; edges; edges &= edges - 1) {
        const uint32_t k = static_cast<uint32_t>(std::countr_zero(edges));
        *out++ = encodeEdge(static_cast<uint32_t>(b * kBlock + k), block[k], bpm);
      }
      std::memset(block, 0, kBlock);
    }
    return static_cast<size_t>(out - begin);
  }

  uint32_t capacity() const { return capacity_; }

 private:
  uint32_t capacity_ = 0;
  std::vector<int8_t> multiplicities_;
};

}  // namespace sombra

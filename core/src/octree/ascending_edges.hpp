#pragma once
// Collects (instance, multiplicity) pairs in any order and emits them as Alg. 14 values in
// ascending instance order: a bitmap over all instances plus a multiplicity byte each, so the
// cost is one write per edge and one scan of instanceCount / 64 words, cheaper than sorting the
// tens of thousands of edges a traversal yields. Every instance may be added at most once.
#include <bit>
#include <cstdint>
#include <vector>

#include "sombra/silhouette/encoding.hpp"

namespace sombra {

class AscendingEdges {
 public:
  void reset(uint32_t instanceCount) {
    words_.assign((size_t{instanceCount} + 63) / 64, 0);
    multiplicities_.resize(instanceCount);
  }
  // Adds through raw pointers, so that a hot loop keeps them in registers (the set itself is
  // usually thread_local, whose every access the compiler would otherwise recompute).
  struct Writer {
    uint64_t* words;
    int8_t* multiplicities;
    void add(uint32_t instance, int multiplicity) const {
      words[instance >> 6] |= uint64_t{1} << (instance & 63);
      multiplicities[instance] = static_cast<int8_t>(multiplicity);
    }
    // add() for ascending instances with one multiplicity: the bits of one word gather in a
    // register, so that neighbouring IDs do not serialize on read-modify-writes of that word.
    template <class NextId>
    void addAscending(uint32_t count, int multiplicity, NextId nextId) const {
      if (count == 0) return;
      uint32_t instance = nextId();
      uint32_t word = instance >> 6;
      uint64_t bits = 0;
      for (uint32_t k = 0;;) {
        multiplicities[instance] = static_cast<int8_t>(multiplicity);
        bits |= uint64_t{1} << (instance & 63);
        if (++k == count) break;
        instance = nextId();
        if ((instance >> 6) != word) {
          words[word] |= bits;
          word = instance >> 6;
          bits = 0;
        }
      }
      words[word] |= bits;
    }
  };
  Writer writer() { return {words_.data(), multiplicities_.data()}; }

  // Writes the encoded edges in ascending instance order to out (room for every added edge),
  // clears the set and returns how many.
  size_t drain(uint32_t* out, uint32_t bpm) {
    uint32_t* const begin = out;
    for (size_t w = 0; w < words_.size(); ++w) {
      uint64_t bits = words_[w];
      if (!bits) continue;
      words_[w] = 0;
      do {
        const uint32_t instance = static_cast<uint32_t>(w * 64 + static_cast<size_t>(std::countr_zero(bits)));
        *out++ = encodeEdge(instance, multiplicities_[instance], bpm);
        bits &= bits - 1;
      } while (bits);
    }
    return static_cast<size_t>(out - begin);
  }
  size_t capacity() const { return multiplicities_.size(); }

 private:
  std::vector<uint64_t> words_;
  std::vector<int8_t> multiplicities_;
};

}  // namespace sombra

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
  };
  Writer writer() { return {words_.data(), multiplicities_.data()}; }

  // Appends the encoded edges in ascending instance order and clears the set.
  void drain(std::vector<uint32_t>& out, uint32_t bpm) {
    for (size_t w = 0; w < words_.size(); ++w) {
      uint64_t bits = words_[w];
      if (!bits) continue;
      words_[w] = 0;
      do {
        const uint32_t instance = static_cast<uint32_t>(w * 64 + static_cast<size_t>(std::countr_zero(bits)));
        out.push_back(encodeEdge(instance, multiplicities_[instance], bpm));
        bits &= bits - 1;
      } while (bits);
    }
  }
  size_t capacity() const { return multiplicities_.size(); }

 private:
  std::vector<uint64_t> words_;
  std::vector<int8_t> multiplicities_;
};

}  // namespace sombra

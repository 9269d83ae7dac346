#pragma once
// How an octree group's edge instance IDs are stored (Octree::idBytes, octree.hpp): ascending and
// delta coded (ID - previous - 1, the first from -1), in blocks of kIdBlock deltas. A block is a
// byte holding the bit width w (0..32) of its largest delta, then its n deltas (kIdBlock, fewer in
// a group's last block) in w bits each, least significant bit first, in ceil(n w / 8) bytes.
// Fixed widths decode with a counted loop and no data-dependent branch or load chain, three times
// faster than LEB128 varints (Conference: 0.10 against 0.30 ms for a light's 115 k IDs), for
// 1.32 bytes per ID against the varints' 1.30.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace sombra {

inline constexpr uint32_t kIdBlock = 16;

// Bytes a decoder may read past the last block of a tree's IDs (the trees' padding, octree.hpp).
inline constexpr uint32_t kIdReadAhead = 8;  // a word read at the last delta, which may take no bits

// Appends the blocks of the ascending `ids` (at least one) to out.
inline void appendIdBlocks(const std::vector<uint32_t>& ids, std::vector<uint8_t>& out) {
  uint32_t previous = UINT32_MAX;
  for (size_t first = 0; first < ids.size(); first += kIdBlock) {
    const size_t n = std::min<size_t>(kIdBlock, ids.size() - first);
    uint32_t deltas[kIdBlock];
    uint32_t width = 0;
    for (size_t k = 0; k < n; ++k) {
      deltas[k] = ids[first + k] - previous - 1;
      previous = ids[first + k];
      while (width < 32 && (deltas[k] >> width) != 0) ++width;
    }
    out.push_back(static_cast<uint8_t>(width));
    const size_t base = out.size();
    out.resize(base + (n * width + 7) / 8, 0);
    for (size_t k = 0; k < n; ++k)
      for (uint32_t b = 0; b < width; ++b)
        if ((deltas[k] >> b) & 1) {
          const size_t bit = k * width + b;
          out[base + bit / 8] |= static_cast<uint8_t>(1u << (bit % 8));
        }
  }
}

// Decodes one block of n deltas at `bytes`: calls visit(id) for each of its IDs, in ascending
// order, `id` holding the ID before them (UINT32_MAX before a group's first) and then the last;
// returns the next block. Reads up to kIdReadAhead bytes past the block. Always inlined, so that
// `visit` inlines too where the caller is compiled for another target (Highway's): a call per ID
// otherwise, which GCC does not inline across the target attribute.
template <class Visit>
[[gnu::always_inline]] inline const uint8_t* decodeIdBlock(const uint8_t* bytes, uint32_t n, uint32_t& id, Visit&& visit) {
  const uint32_t width = *bytes++;
  const uint64_t mask = (uint64_t{1} << width) - 1;
  uint32_t current = id;
  for (uint32_t k = 0, bit = 0; k < n; ++k, bit += width) {
    uint64_t word;
    std::memcpy(&word, bytes + bit / 8, 8);
    current += static_cast<uint32_t>((word >> (bit % 8)) & mask) + 1;
    visit(current);
  }
  id = current;
  return bytes + (n * width + 7) / 8;
}

// Calls visit(id) for each of the `count` IDs of the group whose blocks start at `bytes`, in
// ascending order, and returns the end of its blocks. Always inlined, as decodeIdBlock.
template <class Visit>
[[gnu::always_inline]] inline const uint8_t* forEachGroupId(const uint8_t* bytes, uint32_t count, Visit&& visit) {
  uint32_t id = UINT32_MAX;
  for (uint32_t first = 0; first < count; first += kIdBlock) bytes = decodeIdBlock(bytes, std::min(kIdBlock, count - first), id, visit);
  return bytes;
}

// A group's IDs one at a time, for walking several groups side by side.
class GroupIdReader {
 public:
  GroupIdReader(const uint8_t* bytes, uint32_t count) : block_(bytes), remaining_(count) {}

  uint32_t remaining() const { return remaining_; }
  // The next ID; remaining() must be > 0.
  uint32_t next() {
    if (k_ == n_) {
      block_ += n_ == 0 ? 0 : 1 + (n_ * width_ + 7) / 8;
      n_ = std::min(kIdBlock, remaining_);
      width_ = *block_;
      k_ = 0;
    }
    const uint32_t bit = k_++ * width_;
    uint64_t word;
    std::memcpy(&word, block_ + 1 + bit / 8, 8);
    --remaining_;
    return id_ += static_cast<uint32_t>((word >> (bit % 8)) & ((uint64_t{1} << width_) - 1)) + 1;
  }

 private:
  const uint8_t* block_;
  uint32_t remaining_;
  uint32_t id_ = UINT32_MAX;
  uint32_t k_ = 0, n_ = 0, width_ = 0;  // within the current block
};

}  // namespace sombra

#pragma once
// Alg. 14: an edge instance ID and its multiplicity packed in one 32-bit value, the silhouette
// format shared by every kernel (CPU and GPU).
#include <cstdint>

namespace sombra {

// Bits for a two's-complement multiplicity in [-maxOpposite, maxOpposite].
constexpr uint32_t bitsPerMultiplicity(uint32_t maxOppositeVertices) {
  uint32_t bits = 1;
  while ((1u << (bits - 1)) <= maxOppositeVertices) ++bits;
  return bits;
}

// Instance IDs must be below this to leave room for `bpm` multiplicity bits.
constexpr uint64_t encodableInstances(uint32_t bpm) { return bpm >= 32 ? 0 : uint64_t{1} << (32 - bpm); }

constexpr uint32_t encodeEdge(uint32_t instance, int multiplicity, uint32_t bpm) {
  return (instance << bpm) | (static_cast<uint32_t>(multiplicity) & ((1u << bpm) - 1u));
}

constexpr uint32_t decodeInstance(uint32_t encoded, uint32_t bpm) { return encoded >> bpm; }

constexpr int decodeMultiplicity(uint32_t encoded, uint32_t bpm) {
  const uint32_t m = encoded & ((1u << bpm) - 1u);
  const uint32_t signBit = 1u << (bpm - 1u);
  return static_cast<int>(m ^ signBit) - static_cast<int>(signBit);
}

}  // namespace sombra

#pragma once
// LEB128 varints for the delta-coded ID lists of octree groups (octree.hpp).
#include <cstdint>
#include <vector>

namespace sombra::varint {

inline void append(std::vector<uint8_t>& out, uint32_t value) {
  while (value >= 0x80) {
    out.push_back(static_cast<uint8_t>(value | 0x80));
    value >>= 7;
  }
  out.push_back(static_cast<uint8_t>(value));
}

// Reads one varint at p (the caller knows it is complete) and advances p.
inline uint32_t read(const uint8_t*& p) {
  uint32_t value = *p & 0x7F;
  for (uint32_t shift = 7; *p++ & 0x80; shift += 7) value |= static_cast<uint32_t>(*p & 0x7F) << shift;
  return value;
}

// read() for a stream followed by at least one readable byte: the common 1- and 2-byte values
// decode without a data-dependent branch (deltas in a group are mostly below 2^14).
inline uint32_t readAhead(const uint8_t*& p) {
  const uint32_t b0 = p[0], b1 = p[1];
  const uint32_t more = b0 >> 7;
  if (more & (b1 >> 7)) return read(p);
  p += 1 + more;
  return (b0 & 0x7F) | (((b1 & 0x7F) << 7) & (0u - more));
}

}  // namespace sombra::varint

#include "sombra/octree/parameters.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace sombra {

void validate(const OctreeParameters& parameters) {
  if (parameters.depth < 1 || parameters.depth > kMaxOctreeDepth)
    throw std::invalid_argument(fmt::format("octree depth {} is not in 1..{}", parameters.depth, kMaxOctreeDepth));
  if (!std::isfinite(parameters.scale) || parameters.scale <= 0.0f)
    throw std::invalid_argument(fmt::format("octree scale {} is not a finite number > 0", parameters.scale));
  if (parameters.outsideDepth > kMaxOutsideDepth)
    throw std::invalid_argument(
        fmt::format("outside depth {} is not in 0..{}", parameters.outsideDepth, kMaxOutsideDepth));
  if (!std::isfinite(parameters.outsideFar) || parameters.outsideFar <= 1.0f || parameters.outsideFar > 0x1p40f)
    throw std::invalid_argument(
        fmt::format("outside far distance {} is not a finite number in (1, 2^40]", parameters.outsideFar));
}

OctreeCompression parseCompression(const std::string& name) {
  if (name == "all-siblings") return OctreeCompression::AllSiblings;
  if (name == "bitmask8") return OctreeCompression::Bitmask8;
  throw std::invalid_argument("unknown octree compression '" + name + "' (all-siblings | bitmask8)");
}

const char* toString(OctreeCompression compression) {
  return compression == OctreeCompression::AllSiblings ? "all-siblings" : "bitmask8";
}

}  // namespace sombra

#pragma once
// Octree cache files. Layout (little endian): magic "SOMBRAOT", u32 format version, u32 header
// size, u64 key, u64 payload size, u64 FNV-1a-64 (over 8-byte words) of the payload, payload.
// The key hashes everything the octree depends on: the instance planes and the parameters with
// the root box (outside hierarchy settings included), so a file for other geometry or settings,
// or one with or without the outside hierarchy where the other is asked for, is never used.
#include <cstdint>
#include <string>

#include "sombra/octree/build.hpp"
#include "sombra/octree/octree.hpp"

namespace sombra {

// 2: the outside hierarchy's six face trees follow the octree's arrays when outsideDepth > 0.
// 3: IDs in blocks of one bit width (id_blocks.hpp) where 2 had LEB128 varints; 8 bytes of
// padding after each tree's IDs (kIdBytesPadding) where 2 had 4.
inline constexpr uint32_t kOctreeFileVersion = 3;

uint64_t octreeKey(const EdgeAdjacency& adjacency, const Bounds& sceneBounds, const OctreeParameters& parameters);

// Throws InputError(path, ...) when the file cannot be written.
void writeOctreeFile(const std::string& path, const Octree& octree, uint64_t key);

// Throws InputError(path, problem) for a missing, truncated, corrupted, other-version or
// other-key file, or one whose contents are inconsistent.
Octree readOctreeFile(const std::string& path, uint64_t expectedKey);

enum class OctreeSource { Cache, Built };

// Reads the cache if it is valid for this geometry and these parameters; otherwise reports why
// (spdlog warn, unless the file simply does not exist), builds, and writes the file.
Octree loadOrBuildOctree(const EdgeAdjacency& adjacency, const Bounds& sceneBounds, const OctreeParameters& parameters,
                         const std::string& path, const OctreeBuildOptions& options = {},
                         OctreeSource* source = nullptr);

}  // namespace sombra

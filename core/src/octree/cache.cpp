#include "sombra/octree/cache.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include "sombra/octree/id_blocks.hpp"
#include "sombra/util/fnv_hash.hpp"
#include "sombra/octree/instance_planes.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr char kMagic[8] = {'S', 'O', 'M', 'B', 'R', 'A', 'O', 'T'};

struct FileHeader {
  char magic[8];
  uint32_t version;
  uint32_t headerBytes;
  uint64_t key;
  uint64_t payloadBytes;
  uint64_t checksum;
};
static_assert(sizeof(FileHeader) == 40);
static_assert(std::is_trivially_copyable_v<OctreeGroup> && sizeof(OctreeGroup) == 16);

struct PayloadHead {
  uint32_t depth;
  float scale;
  uint32_t compression;
  uint32_t smallGroupThreshold;
  double rootMin[3];
  double rootMax[3];
  uint32_t instanceCount;
  uint32_t bitsPerMultiplicity;
  uint64_t nodeEntries;
  uint64_t groupCount;
  uint64_t byteCount;
  uint32_t outsideDepth;
  float outsideFar;
};

// Sizes of one tree's arrays; the outside hierarchy's six follow the octree's arrays.
struct TreeHead {
  uint64_t nodeEntries;
  uint64_t groupCount;
  uint64_t byteCount;
};

uint64_t checksum(const std::vector<uint8_t>& payload) {
  Fnv1a64 hash;
  hash.add(payload.data(), payload.size());
  return hash.value();
}

template <class T>
void appendArray(std::vector<uint8_t>& out, const T* data, size_t count) {
  const auto* bytes = reinterpret_cast<const uint8_t*>(data);
  out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

class PayloadReader {
 public:
  PayloadReader(const std::string& path, const std::vector<uint8_t>& payload) : path_(path), payload_(payload) {}
  template <class T>
  void read(T* out, size_t count) {
    if (count > (payload_.size() - offset_) / sizeof(T)) throw InputError(path_, "octree payload is shorter than its header says");
    std::memcpy(static_cast<void*>(out), payload_.data() + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
  }
  bool atEnd() const { return offset_ == payload_.size(); }

 private:
  const std::string& path_;
  const std::vector<uint8_t>& payload_;
  size_t offset_ = 0;
};

struct TreeRef {
  const char* name;  // for messages
  uint32_t depth;
  std::vector<uint64_t>& nodeFirstGroup;
  std::vector<OctreeGroup>& groups;
  std::vector<uint8_t>& idBytes;
};

void appendTree(std::vector<uint8_t>& payload, const std::vector<uint64_t>& nodeFirstGroup,
                const std::vector<OctreeGroup>& groups, const std::vector<uint8_t>& idBytes) {
  appendArray(payload, nodeFirstGroup.data(), nodeFirstGroup.size());
  appendArray(payload, groups.data(), groups.size());
  appendArray(payload, idBytes.data(), idBytes.size());
}

void readTree(const std::string& path, PayloadReader& reader, size_t payloadBytes, const TreeHead& head,
              const TreeRef& tree) {
  if (head.nodeEntries != OctreeGeometry::levelOffset(tree.depth + 1) + 1)
    throw InputError(path, fmt::format("{} node count does not match its depth", tree.name));
  if (head.groupCount > payloadBytes / sizeof(OctreeGroup) || head.byteCount > payloadBytes)
    throw InputError(path, "octree payload is shorter than its header says");
  tree.nodeFirstGroup.resize(head.nodeEntries);
  reader.read(tree.nodeFirstGroup.data(), tree.nodeFirstGroup.size());
  tree.groups.resize(head.groupCount);
  reader.read(tree.groups.data(), tree.groups.size());
  tree.idBytes.resize(head.byteCount);
  reader.read(tree.idBytes.data(), tree.idBytes.size());
}

// Everything traversal relies on: node ranges, masks, multiplicities, and that every group's
// ID blocks decode to ascending IDs below instanceCount and end where the next group starts.
void checkConsistency(const std::string& path, const Octree& octree, const TreeRef& tree) {
  const auto bad = [&](const std::string& problem) {
    throw InputError(path, fmt::format("inconsistent {}: {}", tree.name, problem));
  };
  const uint64_t nodeCount = OctreeGeometry::levelOffset(tree.depth + 1);
  if (tree.nodeFirstGroup.size() != nodeCount + 1) bad("node count does not match its depth");
  if (tree.nodeFirstGroup.front() != 0 || tree.nodeFirstGroup.back() != tree.groups.size()) bad("node ranges");
  for (size_t n = 0; n + 1 < tree.nodeFirstGroup.size(); ++n)
    if (tree.nodeFirstGroup[n] > tree.nodeFirstGroup[n + 1]) bad("node ranges are not ascending");
  const uint64_t lowest = OctreeGeometry::levelOffset(tree.depth);
  const int maxMultiplicity = (1 << (octree.bitsPerMultiplicity - 1)) - 1;
  for (uint64_t n = 0; n < nodeCount; ++n)
    for (uint64_t g = tree.nodeFirstGroup[n]; g < tree.nodeFirstGroup[n + 1]; ++g) {
      const OctreeGroup& group = tree.groups[g];
      if (group.mask == 0 || (n >= lowest && group.mask != 0xFF)) bad("a group mask");
      if (group.count == 0 || std::abs(group.multiplicity) > maxMultiplicity) bad("a group count or multiplicity");
    }
  if (tree.idBytes.size() < kIdBytesPadding) bad("the ID bytes lack their padding");
  const uint64_t idEnd = tree.idBytes.size() - kIdBytesPadding;
  std::atomic<bool> ok{true};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tree.groups.size(), 1024), [&](const auto& range) {
    for (size_t g = range.begin(); g != range.end() && ok; ++g) {
      const OctreeGroup& group = tree.groups[g];
      const uint64_t end = g + 1 < tree.groups.size() ? tree.groups[g + 1].byteOffset : idEnd;
      if (group.byteOffset > end || end > idEnd) {
        ok = false;
        break;
      }
      // Block by block (id_blocks.hpp), each within the group's bytes.
      const uint8_t* p = tree.idBytes.data() + group.byteOffset;
      const uint8_t* const stop = tree.idBytes.data() + end;
      int64_t previous = -1;
      for (uint32_t first = 0; first < group.count && ok; first += kIdBlock) {
        const uint32_t n = std::min(kIdBlock, group.count - first);
        if (p == stop || *p > 32) {
          ok = false;
          break;
        }
        const uint32_t width = *p++;
        if (uint64_t(stop - p) < (n * width + 7) / 8) {
          ok = false;
          break;
        }
        // Words may reach into the padding: the check above kept every block before idEnd.
        for (uint32_t k = 0, bit = 0; k < n; ++k, bit += width) {
          uint64_t word;
          std::memcpy(&word, p + bit / 8, 8);
          previous += static_cast<int64_t>((word >> (bit % 8)) & ((uint64_t{1} << width) - 1)) + 1;
        }
        p += (n * width + 7) / 8;
        if (previous >= static_cast<int64_t>(octree.instanceCount)) ok = false;
      }
      if (p != stop) ok = false;
    }
  });
  if (!ok) bad("a group's edge IDs do not decode");
}

}  // namespace

uint64_t octreeKey(const EdgeAdjacency& adjacency, const Bounds& sceneBounds, const OctreeParameters& parameters) {
  const InstancePlanes planes(adjacency);
  Fnv1a64 hash;
  hash.addValue(kOctreeFileVersion);
  hash.addValue(planes.instanceCount());
  hash.addValue(planes.slotCount());
  hash.addValue(adjacency.maxOppositeVertices);
  if (planes.instanceCount() > 0) hash.add(planes.slots(0), sizeof(glm::vec4) * planes.instanceCount() * planes.slotCount());
  hash.addValue(sceneBounds.min);
  hash.addValue(sceneBounds.max);
  hash.addValue(parameters.depth);
  hash.addValue(parameters.scale);
  hash.addValue(static_cast<uint32_t>(parameters.compression));
  hash.addValue(parameters.smallGroupThreshold);
  hash.addValue(parameters.outsideDepth);
  hash.addValue(parameters.outsideFar);
  return hash.value();
}

void writeOctreeFile(const std::string& path, const Octree& octree, uint64_t key) {
  PayloadHead head{};
  head.depth = octree.parameters.depth;
  head.scale = octree.parameters.scale;
  head.compression = static_cast<uint32_t>(octree.parameters.compression);
  head.smallGroupThreshold = octree.parameters.smallGroupThreshold;
  for (int a = 0; a < 3; ++a) {
    head.rootMin[a] = octree.geometry.rootMin()[a];
    head.rootMax[a] = octree.geometry.rootMax()[a];
  }
  head.instanceCount = octree.instanceCount;
  head.bitsPerMultiplicity = octree.bitsPerMultiplicity;
  head.nodeEntries = octree.nodeFirstGroup.size();
  head.groupCount = octree.groups.size();
  head.byteCount = octree.idBytes.size();
  head.outsideDepth = octree.parameters.outsideDepth;
  head.outsideFar = octree.parameters.outsideFar;
  std::vector<uint8_t> payload;
  payload.reserve(sizeof head + octree.bytes() + octree.outside.bytes() + 6 * sizeof(TreeHead));
  appendArray(payload, &head, 1);
  appendTree(payload, octree.nodeFirstGroup, octree.groups, octree.idBytes);
  if (head.outsideDepth > 0)
    for (const OutsideFaceTree& face : octree.outside.faces) {
      const TreeHead tree{face.nodeFirstGroup.size(), face.groups.size(), face.idBytes.size()};
      appendArray(payload, &tree, 1);
      appendTree(payload, face.nodeFirstGroup, face.groups, face.idBytes);
    }

  FileHeader header{};
  std::memcpy(header.magic, kMagic, sizeof kMagic);
  header.version = kOctreeFileVersion;
  header.headerBytes = sizeof header;
  header.key = key;
  header.payloadBytes = payload.size();
  header.checksum = checksum(payload);

  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(&header), sizeof header);
    file.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
    if (!file) throw InputError(path, "cannot write the octree cache file");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw InputError(path, "cannot write the octree cache file: " + error.message());
}

Octree readOctreeFile(const std::string& path, uint64_t expectedKey) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open the octree cache file");
  FileHeader header{};
  if (!file.read(reinterpret_cast<char*>(&header), sizeof header)) throw InputError(path, "truncated octree header");
  if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0) throw InputError(path, "not a sombra octree file");
  if (header.version != kOctreeFileVersion || header.headerBytes != sizeof header)
    throw InputError(path, fmt::format("octree file version {} (expected {})", header.version, kOctreeFileVersion));
  if (header.key != expectedKey)
    throw InputError(path, "octree was built for other geometry or parameters (key mismatch)");
  file.seekg(0, std::ios::end);
  const uint64_t fileBytes = static_cast<uint64_t>(file.tellg());
  if (fileBytes != sizeof header + header.payloadBytes)
    throw InputError(path, fmt::format("octree file is {} bytes, its header says {}", fileBytes,
                                       sizeof header + header.payloadBytes));
  std::vector<uint8_t> payload(header.payloadBytes);
  file.seekg(sizeof header);
  if (!file.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(payload.size())))
    throw InputError(path, "truncated octree payload");
  if (checksum(payload) != header.checksum) throw InputError(path, "octree checksum mismatch (corrupted file)");

  PayloadReader reader(path, payload);
  PayloadHead head{};
  reader.read(&head, 1);
  Octree octree;
  octree.parameters.depth = head.depth;
  octree.parameters.scale = head.scale;
  if (head.compression > static_cast<uint32_t>(OctreeCompression::Bitmask8)) throw InputError(path, "unknown octree compression");
  octree.parameters.compression = static_cast<OctreeCompression>(head.compression);
  octree.parameters.smallGroupThreshold = head.smallGroupThreshold;
  octree.parameters.outsideDepth = head.outsideDepth;
  octree.parameters.outsideFar = head.outsideFar;
  try {
    validate(octree.parameters);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  if (head.bitsPerMultiplicity < 2 || head.bitsPerMultiplicity > 8) throw InputError(path, "bad bits per multiplicity");
  octree.geometry = OctreeGeometry(glm::dvec3(head.rootMin[0], head.rootMin[1], head.rootMin[2]),
                                   glm::dvec3(head.rootMax[0], head.rootMax[1], head.rootMax[2]), head.depth);
  octree.instanceCount = head.instanceCount;
  octree.bitsPerMultiplicity = head.bitsPerMultiplicity;
  const TreeRef inside{"octree", head.depth, octree.nodeFirstGroup, octree.groups, octree.idBytes};
  readTree(path, reader, payload.size(), {head.nodeEntries, head.groupCount, head.byteCount}, inside);
  std::vector<TreeRef> trees{inside};
  if (head.outsideDepth > 0) {
    octree.outside.geometry = OutsideGeometry(octree.geometry.rootMin(), octree.geometry.rootMax(), head.outsideDepth,
                                              head.outsideFar);
    for (OutsideFaceTree& face : octree.outside.faces) {
      TreeHead treeHead{};
      reader.read(&treeHead, 1);
      trees.push_back({"outside hierarchy", head.outsideDepth, face.nodeFirstGroup, face.groups, face.idBytes});
      readTree(path, reader, payload.size(), treeHead, trees.back());
    }
  }
  if (!reader.atEnd()) throw InputError(path, "octree payload is longer than its header says");
  for (const TreeRef& tree : trees) checkConsistency(path, octree, tree);
  return octree;
}

Octree loadOrBuildOctree(const EdgeAdjacency& adjacency, const Bounds& sceneBounds, const OctreeParameters& parameters,
                         const std::string& path, const OctreeBuildOptions& options, OctreeSource* source) {
  const uint64_t key = octreeKey(adjacency, sceneBounds, parameters);
  if (std::filesystem::exists(path)) {
    try {
      Octree octree = readOctreeFile(path, key);
      if (source) *source = OctreeSource::Cache;
      return octree;
    } catch (const InputError& e) {
      spdlog::warn("{}; rebuilding the octree", e.what());
    }
  }
  Octree octree = buildOctree(adjacency, sceneBounds, parameters, options);
  try {
    writeOctreeFile(path, octree, key);
  } catch (const InputError& e) {
    spdlog::warn("{}", e.what());
  }
  if (source) *source = OctreeSource::Built;
  return octree;
}

}  // namespace sombra

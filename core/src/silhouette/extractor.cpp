#include "sombra/silhouette/extractor.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

#include "kernels.hpp"
#include "sombra/silhouette/encoding.hpp"

namespace sombra {
namespace {

// Blocks per task of the Threads kernel: 16K instances, about 1 MiB of planes for 2 slots, large
// enough to hide the task overhead and small enough to balance two to a few dozen cores.
constexpr size_t kChunkBlocks = 1024;

}  // namespace

SilhouetteExtractor::SilhouetteExtractor(const EdgeAdjacency& adjacency) : adjacency_(adjacency) {
  result_.bitsPerMultiplicity = bitsPerMultiplicity(adjacency.maxOppositeVertices);
  checkEncodableInstances(adjacency.instanceCount(), result_.bitsPerMultiplicity);
}

SilhouetteExtractor::~SilhouetteExtractor() = default;

const EdgePlanes& SilhouetteExtractor::planes() {
  if (!planes_) planes_ = std::make_unique<EdgePlanes>(adjacency_);
  return *planes_;
}

const Silhouette& SilhouetteExtractor::extract(const glm::vec4& light, MultiplicityAlgorithm algorithm,
                                               SilhouetteKernel kernel) {
  checkSilhouetteLight(light);
  if (algorithm != MultiplicityAlgorithm::ReferenceEdge && kernel != SilhouetteKernel::Scalar)
    throw std::invalid_argument(std::string("the ") + toString(algorithm) + " algorithm has no " +
                                toString(kernel) + " kernel (only scalar)");
  switch (algorithm) {
    case MultiplicityAlgorithm::Naive:
      result_.encoded.clear();
      kernels::naiveMultiplicities(adjacency_, light, result_.bitsPerMultiplicity, result_.encoded);
      break;
    case MultiplicityAlgorithm::Robust3:
      result_.encoded.clear();
      kernels::robust3Multiplicities(adjacency_, light, result_.bitsPerMultiplicity, result_.encoded);
      break;
    case MultiplicityAlgorithm::ReferenceEdge:
      extractReferenceEdge(light, kernel);
      break;
  }
  return result_;
}

void SilhouetteExtractor::extractReferenceEdge(const glm::vec4& light, SilhouetteKernel kernel) {
  const EdgePlanes& p = planes();
  const size_t blocks = p.blockCount();
  if (!scratch_ && blocks > 0) {
    scratch_ = hwy::AllocateAligned<uint32_t>(blocks * EdgePlanes::kLanes);
    if (!scratch_) throw std::bad_alloc();
  }
  uint32_t* const scratch = scratch_.get();
  if (kernel == SilhouetteKernel::OpenCl) {
    if (!openCl_) openCl_ = std::make_unique<kernels::OpenClReferenceEdge>(p);
    const size_t count = openCl_->run(light, scratch);
    result_.encoded.assign(scratch, scratch + count);
    return;
  }
  if (kernel != SilhouetteKernel::Threads) {
    const size_t count = kernel == SilhouetteKernel::Scalar ? kernels::referenceEdgeScalar(p, 0, blocks, light, scratch)
                                                            : kernels::referenceEdgeSimd(p, 0, blocks, light, scratch);
    result_.encoded.assign(scratch, scratch + count);
    return;
  }
  // Chunk c writes its instances to its own range of the scratch; the ranges are then packed in
  // chunk order, which is instance order, so the output equals the single-threaded one.
  const size_t chunks = (blocks + kChunkBlocks - 1) / kChunkBlocks;
  chunkOffsets_.assign(chunks + 1, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t c = r.begin(); c != r.end(); ++c) {
      const size_t first = c * kChunkBlocks, last = std::min(blocks, first + kChunkBlocks);
      chunkOffsets_[c + 1] = kernels::referenceEdgeSimd(p, first, last, light, scratch + first * EdgePlanes::kLanes);
    }
  });
  for (size_t c = 0; c < chunks; ++c) chunkOffsets_[c + 1] += chunkOffsets_[c];
  result_.encoded.resize(chunkOffsets_[chunks]);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 16), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t c = r.begin(); c != r.end(); ++c) {
      const size_t count = chunkOffsets_[c + 1] - chunkOffsets_[c];
      if (count > 0)
        std::memcpy(result_.encoded.data() + chunkOffsets_[c], scratch + c * kChunkBlocks * EdgePlanes::kLanes,
                    count * sizeof(uint32_t));
    }
  });
}

}  // namespace sombra

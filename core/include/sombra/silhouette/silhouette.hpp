#pragma once
// Silhouette extraction on the CPU: for every edge instance, the multiplicity of A->B towards a
// homogeneous light (w = 0: directional), output as Alg. 14 encoded values for the non-zero ones.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/topology/adjacency.hpp"

namespace sombra {

enum class MultiplicityAlgorithm {
  Naive,          // Kim, Alg. 4: each edge tests its opposite vertices against its own light plane
  Robust3,        // Alg. 5: an opposite vertex counts only if all three edges of its triangle agree
  ReferenceEdge,  // Alg. 8-10: one facing per triangle, from its precomputed plane (Ch. 7.7/8.2)
};

// OpenCl: the ReferenceEdge kernel in OpenCL C on the first OpenCL platform with a device (Ch. 5.2);
// UnsupportedError naming OpenCL where there is none.
enum class SilhouetteKernel { Scalar, Simd, Threads, OpenCl };

struct Silhouette {
  uint32_t bitsPerMultiplicity = 0;
  std::vector<uint32_t> encoded;  // ascending instance ID, multiplicity never 0
};

// Throws std::invalid_argument for a kernel the algorithm does not have (Simd, Threads and OpenCl
// exist for ReferenceEdge only) and for a light that is not finite or has w < 0. For repeated
// extraction on one adjacency use SilhouetteExtractor (extractor.hpp), which keeps its buffers.
Silhouette extractSilhouette(const EdgeAdjacency& adjacency, const glm::vec4& light,
                             MultiplicityAlgorithm algorithm = MultiplicityAlgorithm::ReferenceEdge,
                             SilhouetteKernel kernel = SilhouetteKernel::Threads);

// What every silhouette search checks first. Throws std::invalid_argument for a light that is not
// finite or has w < 0.
void checkSilhouetteLight(const glm::vec4& light);
// Throws std::length_error where `instances` edge instance IDs do not fit the Alg. 14 encoding
// beside `bitsPerMultiplicity` bits (encodableInstances()).
void checkEncodableInstances(uint64_t instances, uint32_t bitsPerMultiplicity);

MultiplicityAlgorithm parseAlgorithm(const std::string& name);  // naive | robust3 | reference-edge
SilhouetteKernel parseKernel(const std::string& name);          // scalar | simd | threads | opencl
const char* toString(MultiplicityAlgorithm algorithm);
const char* toString(SilhouetteKernel kernel);

}  // namespace sombra

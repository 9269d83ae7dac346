#include "sombra/silhouette/silhouette.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sombra/silhouette/encoding.hpp"
#include "sombra/silhouette/extractor.hpp"
#include "sombra/util/error.hpp"

namespace sombra {

Silhouette extractSilhouette(const EdgeAdjacency& adjacency, const glm::vec4& light,
                             MultiplicityAlgorithm algorithm, SilhouetteKernel kernel) {
  SilhouetteExtractor extractor(adjacency);
  return extractor.extract(light, algorithm, kernel);
}

void checkSilhouetteLight(const glm::vec4& light) {
  if (!std::isfinite(light.x) || !std::isfinite(light.y) || !std::isfinite(light.z) || !std::isfinite(light.w) ||
      light.w < 0.0f)
    throw std::invalid_argument("the light must be finite with w >= 0");
}

void checkEncodableInstances(uint64_t instances, uint32_t bitsPerMultiplicity) {
  if (instances > encodableInstances(bitsPerMultiplicity))
    throw std::length_error(std::to_string(instances) + " edge instances do not fit 32-bit IDs with " +
                            std::to_string(bitsPerMultiplicity) + " multiplicity bits");
}

MultiplicityAlgorithm parseAlgorithm(const std::string& name) {
  if (name == "naive") return MultiplicityAlgorithm::Naive;
  if (name == "robust3") return MultiplicityAlgorithm::Robust3;
  if (name == "reference-edge") return MultiplicityAlgorithm::ReferenceEdge;
  throw InputError("algorithm '" + name + "'", "unknown (expected naive, robust3 or reference-edge)");
}

SilhouetteKernel parseKernel(const std::string& name) {
  if (name == "scalar") return SilhouetteKernel::Scalar;
  if (name == "simd") return SilhouetteKernel::Simd;
  if (name == "threads") return SilhouetteKernel::Threads;
  if (name == "opencl") return SilhouetteKernel::OpenCl;
  throw InputError("kernel '" + name + "'", "unknown (expected scalar, simd, threads or opencl)");
}

const char* toString(MultiplicityAlgorithm algorithm) {
  switch (algorithm) {
    case MultiplicityAlgorithm::Naive: return "naive";
    case MultiplicityAlgorithm::Robust3: return "robust3";
    case MultiplicityAlgorithm::ReferenceEdge: return "reference-edge";
  }
  return "?";
}

const char* toString(SilhouetteKernel kernel) {
  switch (kernel) {
    case SilhouetteKernel::Scalar: return "scalar";
    case SilhouetteKernel::Simd: return "simd";
    case SilhouetteKernel::Threads: return "threads";
    case SilhouetteKernel::OpenCl: return "opencl";
  }
  return "?";
}

}  // namespace sombra

// Names that are not algorithms or kernels, kernels an algorithm lacks and lights that are not
// lights are rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "silhouette/test_support.hpp"
#include "sombra/silhouette/extractor.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

TEST(SilhouetteNames, RoundTripAndRejectUnknown) {
  for (const auto a : {MultiplicityAlgorithm::Naive, MultiplicityAlgorithm::Robust3, MultiplicityAlgorithm::ReferenceEdge})
    EXPECT_EQ(parseAlgorithm(toString(a)), a);
  for (const auto k : {SilhouetteKernel::Scalar, SilhouetteKernel::Simd, SilhouetteKernel::Threads})
    EXPECT_EQ(parseKernel(toString(k)), k);
  EXPECT_THROW(parseAlgorithm("kim"), InputError);
  EXPECT_THROW(parseAlgorithm(""), InputError);
  EXPECT_THROW(parseAlgorithm("Naive"), InputError);
  EXPECT_THROW(parseKernel("gpu"), InputError);
  EXPECT_THROW(parseKernel("SIMD"), InputError);
}

TEST(KernelChoice, OnlyReferenceEdgeHasSimdAndThreads) {
  const EdgeAdjacency adj = buildAdjacency(test::handScene({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  const glm::vec4 light(0, 0, 1, 1);
  SilhouetteExtractor extractor(adj);
  for (const auto a : {MultiplicityAlgorithm::Naive, MultiplicityAlgorithm::Robust3}) {
    EXPECT_THROW(extractor.extract(light, a, SilhouetteKernel::Simd), std::invalid_argument) << toString(a);
    EXPECT_THROW(extractor.extract(light, a, SilhouetteKernel::Threads), std::invalid_argument) << toString(a);
    EXPECT_THROW(extractSilhouette(adj, light, a, SilhouetteKernel::Simd), std::invalid_argument) << toString(a);
    EXPECT_EQ(extractor.extract(light, a, SilhouetteKernel::Scalar).encoded.size(), 3u) << toString(a);
  }
}

TEST(LightChoice, RejectsNonFiniteAndNegativeW) {
  const EdgeAdjacency adj = buildAdjacency(test::handScene({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  SilhouetteExtractor extractor(adj);
  for (const glm::vec4 light : {glm::vec4(0, 0, 1, -1), glm::vec4(NAN, 0, 1, 1), glm::vec4(0, INFINITY, 1, 0)})
    for (const auto a : {MultiplicityAlgorithm::Naive, MultiplicityAlgorithm::Robust3, MultiplicityAlgorithm::ReferenceEdge})
      EXPECT_THROW(extractor.extract(light, a, SilhouetteKernel::Scalar), std::invalid_argument)
          << toString(a) << " light " << light.x << " " << light.y << " " << light.z << " " << light.w;
}

}  // namespace
}  // namespace sombra

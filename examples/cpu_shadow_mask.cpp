// cpu_shadow_mask SCENE OUT.png [WIDTH HEIGHT]: the exact shadow mask of SCENE (a mesh file or a
// procedural spec such as "default") from its camera and light, traced with Embree on the CPU,
// and the size of the silhouette towards that light.
#include <cstdio>
#include <exception>
#include <string>

#include "sombra/image/image.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/silhouette/silhouette.hpp"
#include "sombra/topology/adjacency.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: %s SCENE OUT.png [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  try {
    const uint32_t width = argc == 5 ? uint32_t(std::stoul(argv[3])) : 320;
    const uint32_t height = argc == 5 ? uint32_t(std::stoul(argv[4])) : 240;
    const sombra::Scene scene = sombra::loadScene(argv[1]);
    const sombra::EdgeAdjacency adjacency = sombra::buildAdjacency(scene);
    const sombra::Silhouette silhouette = sombra::extractSilhouette(adjacency, scene.light);
    const sombra::EmbreeScene embree(scene);
    const sombra::GBuffer gbuffer = sombra::traceGBuffer(embree, scene, scene.camera, width, height);
    const std::vector<uint8_t> mask = sombra::traceShadowMask(embree, gbuffer, scene.light);
    sombra::writePng(argv[2], sombra::maskImage(width, height, mask));
    size_t shadowed = 0;
    for (size_t i = 0; i < mask.size(); ++i) shadowed += gbuffer.triangle[i] != sombra::GBuffer::kNoHit && mask[i] == 0;
    std::printf("%zu triangles, %zu silhouette edges, %zu shadowed pixels of %zu\n", scene.triangles.size(),
                silhouette.encoded.size(), shadowed, mask.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cpu_shadow_mask: %s\n", e.what());
    return 1;
  }
}

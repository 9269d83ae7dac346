// gpu_shadow_mask SCENE METHOD OUT.png [WIDTH HEIGHT]: one Vulkan method's shadow mask of SCENE
// from its camera and light (headless), and the method's stage times.
#include <cstdio>
#include <exception>
#include <string>

#include "sombra/gpu/renderer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/scene/load.hpp"

int main(int argc, char** argv) {
  if (argc != 4 && argc != 6) {
    std::fprintf(stderr, "usage: %s SCENE METHOD OUT.png [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  try {
    const uint32_t width = argc == 6 ? uint32_t(std::stoul(argv[4])) : 320;
    const uint32_t height = argc == 6 ? uint32_t(std::stoul(argv[5])) : 240;
    const sombra::Scene scene = sombra::loadScene(argv[1]);
    sombra::gpu::Renderer renderer(sombra::gpu::DeviceOptions{});
    sombra::gpu::MethodOptions options;
    options.method = sombra::gpu::parseMethod(argv[2]);
    const sombra::gpu::Rendering r = renderer.render(scene, width, height, options);
    sombra::writePng(argv[3], sombra::maskImage(width, height, r.masks.front()));
    std::printf("%s on %s:", sombra::gpu::methodName(options.method).c_str(), renderer.deviceName().c_str());
    for (const auto& [stage, ms] : r.stageMs) std::printf(" %s %.2f ms", stage.c_str(), ms);
    std::printf("\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpu_shadow_mask: %s\n", e.what());
    return 1;
  }
}

#pragma once
// The viewer's frames from the method picked, through the ShadowBackend the CLI's render uses (a
// gpu::Session for Vulkan methods, the Embree reference for rt-cpu): the same G-buffer, mask,
// shaded image and stage times.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shadow_backend.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli::view {

struct Frame {
  GBuffer gbuffer;
  std::vector<uint8_t> mask;  // of the first light; 1 lit
  Image shaded;               // RGB
  std::map<std::string, double> stageMs;
  std::map<std::string, uint64_t> memoryBytes;
};

class FrameSource {
 public:
  // The scene must outlive the source.
  FrameSource(const Scene& scene, const gpu::DeviceOptions& device);
  ~FrameSource();

  // The device's features `method` lacks (empty: it runs; rt-cpu always does).
  std::vector<gpu::DeviceFeature> missingFeatures(const gpu::MethodTraits& method) const;
  const std::string& deviceName() const { return renderer_.deviceName(); }

  // Sets up options.method at width x height, one frame per render() without warm-up. Throws as
  // gpu::Renderer::open(); on a throw the method in use before stays.
  void open(const gpu::MethodOptions& options, uint32_t width, uint32_t height);
  // Remakes what is sized to the view when the size changed.
  void resize(uint32_t width, uint32_t height);
  const std::string& method() const { return method_; }
  Frame render(const gpu::FrameView& view);

  // The exact reference's BVH, built on first use (and traced by rt-cpu).
  const EmbreeScene& reference();

 private:
  std::shared_ptr<const EmbreeScene> sharedReference();

  const Scene& scene_;
  gpu::Renderer renderer_;
  std::string method_;
  uint32_t width_ = 0, height_ = 0;
  std::unique_ptr<ShadowBackend> backend_;
  std::shared_ptr<const EmbreeScene> embree_;
};

}  // namespace sombra::cli::view

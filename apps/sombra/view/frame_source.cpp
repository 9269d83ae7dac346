#include "frame_source.hpp"

namespace sombra::cli::view {

FrameSource::FrameSource(const Scene& scene, const gpu::DeviceOptions& device) : scene_(scene), renderer_(device) {}
FrameSource::~FrameSource() = default;

std::vector<gpu::DeviceFeature> FrameSource::missingFeatures(const gpu::MethodTraits& method) const {
  return method.onDevice ? renderer_.missingFeatures(method) : std::vector<gpu::DeviceFeature>{};
}

void FrameSource::open(const gpu::MethodOptions& options, uint32_t width, uint32_t height) {
  gpu::MethodOptions frameByFrame = options;
  frameByFrame.warmupFrames = 0;
  frameByFrame.measuredFrames = 1;
  const bool onDevice = gpu::findMethod(options.method).onDevice;
  std::unique_ptr<ShadowBackend> backend = openShadowBackend(&renderer_, scene_, width, height, frameByFrame,
                                                             onDevice ? nullptr : sharedReference());
  backend->setUp();
  backend_ = std::move(backend);
  method_ = options.method;
  width_ = width;
  height_ = height;
}

void FrameSource::resize(uint32_t width, uint32_t height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  backend_->resize(width, height);
}

std::shared_ptr<const EmbreeScene> FrameSource::sharedReference() {
  if (!embree_) embree_ = std::make_shared<const EmbreeScene>(scene_);
  return embree_;
}

const EmbreeScene& FrameSource::reference() { return *sharedReference(); }

Frame FrameSource::render(const gpu::FrameView& view) {
  gpu::Rendering r = backend_->render(view);
  Frame frame;
  frame.gbuffer = std::move(r.gbuffer);
  frame.mask = std::move(r.masks.front());
  frame.shaded = std::move(r.shaded);
  frame.stageMs = std::move(r.stageMs);
  frame.memoryBytes = std::move(r.memoryBytes);
  return frame;
}

}  // namespace sombra::cli::view

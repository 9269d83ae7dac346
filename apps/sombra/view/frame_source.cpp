#include "frame_source.hpp"

namespace sombra::cli::view {

FrameSource::FrameSource(const Scene& scene, const gpu::ExternalDevice& device) : scene_(scene), renderer_(device) {}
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
                                                             onDevice ? nullptr : sharedTiles(), CpuFrame::OnePass);
  backend->setUp();
  backend_ = std::move(backend);
  method_ = gpu::methodName(options.method);
  width_ = width;
  height_ = height;
}

void FrameSource::resize(uint32_t width, uint32_t height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  backend_->resize(width, height);
}

std::shared_ptr<const TileTracer> FrameSource::sharedTiles() {
  if (!tiles_) tiles_ = std::make_shared<const TileTracer>(scene_);
  return tiles_;
}

const EmbreeScene& FrameSource::reference() {
  if (!embree_) embree_ = std::make_shared<const EmbreeScene>(scene_);
  return *embree_;
}

void FrameSource::updatePositions(std::span<const glm::vec3> positions) {
  backend_->updatePositions(positions);
  embree_.reset();
  tiles_.reset();
}

gpu::ShadedImage FrameSource::record(VkCommandBuffer cmd, const gpu::FrameView& view) {
  gpu::Session& session = *backend_->session();
  gpu::RecordTargets targets;
  targets.shade = true;
  session.record(cmd, view, targets);
  return session.shaded();
}

Frame FrameSource::render(const gpu::FrameView& view) {
  gpu::Rendering r = backend_->render(view);
  if (onDevice()) ++readbacks_;
  Frame frame;
  frame.gbuffer = std::move(r.gbuffer);
  frame.mask = std::move(r.masks.front());
  frame.shaded = std::move(r.shaded);
  frame.stageMs = std::move(r.stageMs);
  frame.memoryBytes = std::move(r.memoryBytes);
  return frame;
}

void FrameSource::recycle(Frame frame, Image shaded) {
  gpu::Rendering spent;
  spent.gbuffer = std::move(frame.gbuffer);
  spent.masks.push_back(std::move(frame.mask));
  spent.shaded = std::move(shaded);
  backend_->recycle(std::move(spent));
}

}  // namespace sombra::cli::view

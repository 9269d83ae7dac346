#include "frame_source.hpp"

#include "sombra/image/shading.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli::view {

FrameSource::FrameSource(const Scene& scene, const gpu::DeviceOptions& device) : scene_(scene), renderer_(device) {}
FrameSource::~FrameSource() = default;

std::vector<gpu::DeviceFeature> FrameSource::missingFeatures(const gpu::MethodTraits& method) const {
  return method.onDevice ? renderer_.missingFeatures(method) : std::vector<gpu::DeviceFeature>{};
}

void FrameSource::open(const gpu::MethodOptions& options, uint32_t width, uint32_t height) {
  if (gpu::findMethod(options.method).onDevice) {
    gpu::Session session = renderer_.open(scene_, width, height, options);
    session_.emplace(std::move(session));
  } else {
    reference();
    session_.reset();
  }
  options_ = options;
  width_ = width;
  height_ = height;
}

void FrameSource::resize(uint32_t width, uint32_t height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  if (session_) session_->resize(width, height);
}

const EmbreeScene& FrameSource::reference() {
  if (!embree_) embree_ = std::make_unique<EmbreeScene>(scene_);
  return *embree_;
}

Frame FrameSource::render(const gpu::FrameView& view) {
  Frame frame;
  if (session_) {
    gpu::Rendering r = session_->render(view);
    frame.gbuffer = std::move(r.gbuffer);
    frame.mask = std::move(r.masks.front());
    frame.shaded = std::move(r.shaded);
    frame.stageMs = std::move(r.stageMs);
    frame.memoryBytes = std::move(r.memoryBytes);
    return frame;
  }
  const glm::vec4& light = view.lights.front();
  Timer timer;
  frame.gbuffer = traceGBuffer(reference(), scene_, view.camera, width_, height_);
  frame.stageMs["gbuffer"] = timer.milliseconds();
  timer.reset();
  frame.mask = traceShadowMask(reference(), frame.gbuffer, light);
  frame.stageMs["shadow"] = timer.milliseconds();
  timer.reset();
  frame.shaded = shadeGBuffer(frame.gbuffer, frame.mask, triangleBaseColors(scene_), light);
  frame.stageMs["shading"] = timer.milliseconds();
  frame.stageMs["total"] = frame.stageMs["gbuffer"] + frame.stageMs["shadow"] + frame.stageMs["shading"];
  frame.memoryBytes[options_.method] = 0;
  return frame;
}

}  // namespace sombra::cli::view

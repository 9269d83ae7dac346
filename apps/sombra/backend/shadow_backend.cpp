#include "shadow_backend.hpp"

#include <optional>
#include <stdexcept>
#include <utility>

#include "sombra/gpu/stages.hpp"
#include "sombra/reference/exact_shadow_mask.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli {
namespace {

void checkSize(uint32_t width, uint32_t height) {
  if (width == 0 || height == 0) throw std::invalid_argument("the image must have at least one pixel");
}

// The Vulkan methods: a session opened on the first frame, kept across frames and resizes.
class VulkanBackend final : public ShadowBackend {
 public:
  VulkanBackend(gpu::Renderer& renderer, const Scene& scene, uint32_t width, uint32_t height,
                const gpu::MethodOptions& options)
      : renderer_(renderer), scene_(scene), width_(width), height_(height), options_(options) {
    checkSize(width, height);
    if (options.measuredFrames == 0) throw std::invalid_argument("at least one measured frame is needed");
  }

  void setUp() override {
    if (!session_) session_.emplace(renderer_.open(scene_, width_, height_, options_));
  }

  void resize(uint32_t width, uint32_t height) override {
    checkSize(width, height);
    width_ = width;
    height_ = height;
    if (session_) session_->resize(width, height);
  }

  gpu::Rendering render(const gpu::FrameView& view) override {
    setUp();
    for (uint32_t frame = 0; frame < options_.warmupFrames; ++frame) session_->render(view);
    std::map<std::string, double> sums;
    gpu::Rendering r;
    for (uint32_t frame = 0; frame < options_.measuredFrames; ++frame) {
      r = session_->render(view);
      for (const auto& [stage, ms] : r.stageMs) sums[stage] += ms;
    }
    for (auto& [stage, ms] : sums) ms /= options_.measuredFrames;
    r.stageMs = std::move(sums);
    return r;
  }

  gpu::PathTimes renderPath(const std::vector<gpu::FrameView>& frames, uint32_t repeat,
                            const gpu::Progress& progress) override {
    return renderer_.renderPath(scene_, width_, height_, options_, frames, repeat, progress);
  }

 private:
  gpu::Renderer& renderer_;
  const Scene& scene_;
  uint32_t width_, height_;
  gpu::MethodOptions options_;
  std::optional<gpu::Session> session_;
};

// rt-cpu: Embree's primary rays give the G-buffer, one shadow ray per sample and light the masks,
// the rays its tolerances leave in doubt decided by the exact referee (exactShadowMask()).
class ReferenceBackend final : public ShadowBackend {
 public:
  ReferenceBackend(const Scene& scene, uint32_t width, uint32_t height, const std::string& method,
                   std::shared_ptr<const EmbreeScene> embree)
      : scene_(scene), width_(width), height_(height), method_(method), embree_(std::move(embree)), referee_(scene) {
    checkSize(width, height);
    if (!embree_) embree_ = std::make_shared<const EmbreeScene>(scene);
  }

  void setUp() override {}

  void resize(uint32_t width, uint32_t height) override {
    checkSize(width, height);
    width_ = width;
    height_ = height;
  }

  gpu::Rendering render(const gpu::FrameView& view) override {
    gpu::Rendering r;
    if (!rendered_) r.stageMs[gpu::stage::kBvhBuild] = embree_->buildSeconds() * 1e3;
    rendered_ = true;
    r.gbuffer = trace(view, r.stageMs, r.masks, r.redecidedPixels);
    const Timer timer;
    r.shaded = shadeScene(scene_, r.gbuffer, r.masks, view.lights);
    r.stageMs[gpu::stage::kShading] = timer.milliseconds();
    r.stageMs[gpu::stage::kTotal] =
        r.stageMs[gpu::stage::kGBuffer] + r.stageMs[gpu::stage::kShadow] + r.stageMs[gpu::stage::kShading];
    r.memoryBytes[method_] = 0;
    return r;
  }

  gpu::PathTimes renderPath(const std::vector<gpu::FrameView>& frames, uint32_t repeat,
                            const gpu::Progress& progress) override {
    gpu::PathTimes times;
    times.memoryBytes[method_] = 0;
    const uint32_t total = uint32_t(frames.size()) * repeat;
    uint32_t done = 0;
    for (const gpu::FrameView& frame : frames) {
      std::map<std::string, double> sums;
      double redecidedSum = 0.0;
      for (uint32_t r = 0; r < repeat; ++r) {
        std::vector<std::vector<uint8_t>> masks;
        std::vector<uint64_t> redecided;
        trace(frame, sums, masks, redecided);
        for (const uint64_t n : redecided) redecidedSum += double(n);
        if (progress) progress(++done, total);
      }
      for (auto& [stage, ms] : sums) ms /= repeat;
      sums[gpu::stage::kTotal] = sums[gpu::stage::kGBuffer] + sums[gpu::stage::kShadow];
      times.frameStageMs.push_back(sums);
      times.frameCounts.push_back({{"redecided_pixels", redecidedSum / repeat}});
    }
    return times;
  }

 private:
  // The G-buffer of view.camera and a mask per light; adds the times of kGBuffer, kShadow and,
  // with several lights, each light's to `stageMs`; `redecided` gets per light the pixels the
  // referee decided.
  GBuffer trace(const gpu::FrameView& view, std::map<std::string, double>& stageMs,
                std::vector<std::vector<uint8_t>>& masks, std::vector<uint64_t>& redecided) const {
    const Timer timer;
    GBuffer gbuffer = traceGBuffer(*embree_, scene_, view.camera, width_, height_);
    stageMs[gpu::stage::kGBuffer] += timer.milliseconds();
    redecided.assign(view.lights.size(), 0);
    for (uint32_t light = 0; light < view.lights.size(); ++light) {
      ExactShadowMask m = exactShadowMask(*embree_, referee_, view.camera, gbuffer, view.lights[light]);
      masks.push_back(std::move(m.mask));
      redecided[light] = m.redecided;
      stageMs[gpu::stage::kShadow] += m.seconds * 1e3;
      if (view.lights.size() > 1) stageMs[gpu::stage::shadowOfLight(light)] += m.seconds * 1e3;
    }
    return gbuffer;
  }

  const Scene& scene_;
  uint32_t width_, height_;
  std::string method_;
  std::shared_ptr<const EmbreeScene> embree_;
  ExactReferee referee_;
  bool rendered_ = false;
};

}  // namespace

std::unique_ptr<ShadowBackend> openShadowBackend(gpu::Renderer* renderer, const Scene& scene, uint32_t width,
                                                 uint32_t height, const gpu::MethodOptions& options,
                                                 std::shared_ptr<const EmbreeScene> reference) {
  const gpu::MethodTraits& traits = gpu::findMethod(options.method);
  if (!traits.onDevice) return std::make_unique<ReferenceBackend>(scene, width, height, traits.name, std::move(reference));
  if (!renderer) throw std::invalid_argument("method " + traits.name + " needs a Vulkan renderer");
  return std::make_unique<VulkanBackend>(*renderer, scene, width, height, options);
}

}  // namespace sombra::cli

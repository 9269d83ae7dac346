#include "shadow_backend.hpp"

#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/core.h>
#include <tbb/info.h>

#include "sombra/gpu/stages.hpp"
#include "sombra/image/shading.hpp"
#include "sombra/reference/scene_shading.hpp"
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

  void updatePositions(std::span<const glm::vec3> positions) override {
    setUp();
    session_->updatePositions(positions);
  }

  gpu::Session* session() override {
    setUp();
    return &*session_;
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

// rt-cpu: the tile tracer's G-buffer and exact masks, shaded on the CPU, every stage on the
// CPU's threads; a frame writes into the storage of the last one recycled.
class CpuBackend final : public ShadowBackend {
 public:
  CpuBackend(const Scene& scene, uint32_t width, uint32_t height, const std::string& method,
             std::shared_ptr<const TileTracer> tiles, CpuFrame frame)
      : scene_(scene), width_(width), height_(height), method_(method), tiles_(std::move(tiles)), frame_(frame),
        colors_(triangleBaseColors(scene)) {
    checkSize(width, height);
    if (!tiles_) tiles_ = std::make_shared<const TileTracer>(scene);
  }

  void setUp() override {}

  void resize(uint32_t width, uint32_t height) override {
    checkSize(width, height);
    width_ = width;
    height_ = height;
  }

  gpu::Rendering render(const gpu::FrameView& view) override {
    gpu::Rendering r = std::move(spare_);
    spare_ = gpu::Rendering();
    r.stageMs.clear();
    r.memoryBytes.clear();
    if (!rendered_) r.stageMs[gpu::stage::kBvhBuild] = tiles_->buildSeconds() * 1e3;
    rendered_ = true;
    if (updateMs_) r.stageMs[gpu::stage::kUpdate] = *updateMs_;
    updateMs_.reset();
    const Timer frame;
    if (frame_ == CpuFrame::OnePass)
      traceInOnePass(view, r.gbuffer, r.masks, r.redecidedPixels);
    else
      trace(view, r.gbuffer, r.masks, r.stageMs, r.redecidedPixels);
    const Timer timer;
    std::vector<const std::vector<uint8_t>*> masks;
    for (const std::vector<uint8_t>& mask : r.masks) masks.push_back(&mask);
    shadeGBuffer(r.gbuffer, masks, colors_, view.lights, r.shaded);
    r.stageMs[gpu::stage::kShading] = timer.milliseconds();
    r.stageMs[gpu::stage::kTotal] =
        frame_ == CpuFrame::OnePass
            ? frame.milliseconds()
            : r.stageMs[gpu::stage::kGBuffer] + r.stageMs[gpu::stage::kShadow] + r.stageMs[gpu::stage::kShading];
    r.memoryBytes[method_] = 0;
    return r;
  }

  gpu::PathTimes renderPath(const std::vector<gpu::FrameView>& frames, uint32_t repeat,
                            const gpu::Progress& progress) override {
    gpu::PathTimes times;
    times.memoryBytes[method_] = 0;
    const uint32_t total = uint32_t(frames.size()) * repeat;
    uint32_t done = 0;
    gpu::Rendering r;
    for (const gpu::FrameView& frame : frames) {
      std::map<std::string, double> sums;
      double redecided = 0.0;
      for (uint32_t k = 0; k < repeat; ++k) {
        trace(frame, r.gbuffer, r.masks, sums, r.redecidedPixels);
        for (const uint64_t n : r.redecidedPixels) redecided += double(n);
        if (progress) progress(++done, total);
      }
      for (auto& [stage, ms] : sums) ms /= repeat;
      sums[gpu::stage::kTotal] = sums[gpu::stage::kGBuffer] + sums[gpu::stage::kShadow];
      times.frameStageMs.push_back(sums);
      times.frameCounts.push_back({{gpu::count::kRedecidedPixels, redecided / repeat}});
    }
    return times;
  }

  void updatePositions(std::span<const glm::vec3> positions) override {
    if (positions.size() != scene_.positions.size())
      throw std::invalid_argument(
          fmt::format("{} positions given for a scene of {}", positions.size(), scene_.positions.size()));
    const Timer timer;
    Scene moved;
    moved.positions.assign(positions.begin(), positions.end());
    moved.triangles = scene_.triangles;
    tiles_ = std::make_shared<const TileTracer>(moved);
    updateMs_ = timer.milliseconds();
  }

  void recycle(gpu::Rendering spent) override { spare_ = std::move(spent); }

 private:
  // The G-buffer of view.camera and a mask per light, into the storage given; adds the times of
  // kGBuffer, kShadow and, with several lights, each light's to `stageMs`; `redecided` gets per
  // light the rays the float bounds left to the double and exact decisions.
  void trace(const gpu::FrameView& view, GBuffer& gbuffer, std::vector<std::vector<uint8_t>>& masks,
             std::map<std::string, double>& stageMs, std::vector<uint64_t>& redecided) const {
    const Timer timer;
    tiles_->traceGBuffer(view.camera, width_, height_, gbuffer);
    stageMs[gpu::stage::kGBuffer] += timer.milliseconds();
    masks.resize(view.lights.size());
    redecided.assign(view.lights.size(), 0);
    for (uint32_t light = 0; light < view.lights.size(); ++light) {
      TileShadowStats stats;
      tiles_->traceShadowMask(gbuffer, view.camera, view.lights[light], masks[light], &stats);
      redecided[light] = stats.undecided;
      stageMs[gpu::stage::kShadow] += stats.seconds * 1e3;
      if (view.lights.size() > 1) stageMs[gpu::stage::shadowOfLight(light)] += stats.seconds * 1e3;
    }
  }

  // The G-buffer of view.camera and its first light's mask by traceFrame(), the other lights' by
  // traceShadowMask(); `redecided` as trace() gives it.
  void traceInOnePass(const gpu::FrameView& view, GBuffer& gbuffer, std::vector<std::vector<uint8_t>>& masks,
                      std::vector<uint64_t>& redecided) const {
    masks.resize(view.lights.size());
    redecided.assign(view.lights.size(), 0);
    for (uint32_t light = 0; light < view.lights.size(); ++light) {
      TileShadowStats stats;
      if (light == 0)
        tiles_->traceFrame(view.camera, width_, height_, view.lights[0], gbuffer, masks[0], &stats);
      else
        tiles_->traceShadowMask(gbuffer, view.camera, view.lights[light], masks[light], &stats);
      redecided[light] = stats.undecided;
    }
  }

  const Scene& scene_;
  uint32_t width_, height_;
  std::string method_;
  std::shared_ptr<const TileTracer> tiles_;
  CpuFrame frame_;
  std::optional<double> updateMs_;  // the last updatePositions(), for the next render()
  std::vector<glm::vec3> colors_;
  gpu::Rendering spare_;
  bool rendered_ = false;
};

}  // namespace

std::string methodDevice(const gpu::MethodTraits& method, const std::string& gpuDevice) {
  if (method.onDevice) return gpuDevice;
  std::string model;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; model.empty() && std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) model = line.substr(line.find(':') + 2);
  const int threads = tbb::info::default_concurrency();
  return model.empty() ? fmt::format("CPU: {} threads", threads) : fmt::format("CPU: {} threads, {}", threads, model);
}

std::unique_ptr<ShadowBackend> openShadowBackend(gpu::Renderer* renderer, const Scene& scene, uint32_t width,
                                                 uint32_t height, const gpu::MethodOptions& options,
                                                 std::shared_ptr<const TileTracer> tiles, CpuFrame frame) {
  const gpu::MethodTraits& traits = gpu::findMethod(options.method);
  if (!traits.onDevice)
    return std::make_unique<CpuBackend>(scene, width, height, traits.name, std::move(tiles), frame);
  if (!renderer) throw std::invalid_argument("method " + traits.name + " needs a Vulkan renderer");
  return std::make_unique<VulkanBackend>(*renderer, scene, width, height, options);
}

}  // namespace sombra::cli

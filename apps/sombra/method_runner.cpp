#include "method_runner.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/progress.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli {
namespace {

// Validation layers are on in debug builds; any error they report fails the command.
#ifdef NDEBUG
constexpr bool kValidation = false;
#else
constexpr bool kValidation = true;
#endif

constexpr const char* kCpuReference = "rt-cpu";

MethodRendering renderRtCpu(const Scene& scene, uint32_t width, uint32_t height) {
  MethodRendering r;
  const EmbreeScene embree(scene);
  r.timeMs["bvh_build"] = embree.buildSeconds() * 1e3;
  const Timer timer;
  r.gbuffer = traceGBuffer(embree, scene, scene.camera, width, height);
  r.timeMs["gbuffer"] = timer.milliseconds();
  ShadowTraceStats stats;
  r.mask = traceShadowMask(embree, r.gbuffer, scene.light, &stats);
  r.timeMs["shadow"] = stats.seconds * 1e3;
  r.shadowRays = stats.rays;
  r.shadowRaysPerSecond = stats.raysPerSecond;
  r.shaded = shadeScene(scene, r.gbuffer, r.mask);
  return r;
}

}  // namespace

void addMethodOptions(CLI::App& command, MethodSettings& s) {
  command.add_option("--device", s.device, "GPU methods: use the Vulkan device whose name contains this");
  command.add_option("--rt-rebuild", s.rtRebuild, "rt: build the acceleration structures once or every-frame")
      ->check(CLI::IsMember({"once", "every-frame"}))
      ->capture_default_str();
  command.add_option("--algorithm", s.algorithm, "cpusv: silhouette algorithm naive | robust3 | reference-edge")
      ->capture_default_str();
  command.add_option("--kernel", s.kernel, "cpusv: silhouette kernel scalar | simd | threads")->capture_default_str();
  command.add_flag("--zpass", s.zPass,
                   "Stencil methods: z-pass (Heidmann, with the camera's own count) instead of z-fail with caps");
  command.add_option("--disable-feature", s.disabledFeatures,
                     "Treat a device feature as missing (rayQuery, depthClamp, geometryShader, tessellationShader, "
                     "subgroupBallot, subgroupArithmetic)");
  command.add_option("--warmup", s.warmup, "GPU methods: frames rendered first and not timed")->capture_default_str();
}

std::vector<std::string> allMethodNames() {
  std::vector<std::string> names = {kCpuReference};
  for (const std::string& name : gpu::methodNames()) names.push_back(name);
  return names;
}

std::vector<std::string> parseMethodList(const std::string& text) {
  const std::vector<std::string> known = allMethodNames();
  std::vector<std::string> names;
  std::set<std::string> seen;
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError("--methods", fmt::format("unknown method '{}'; available: {}", name, fmt::join(known, ", ")));
    if (!seen.insert(name).second) throw InputError("--methods", fmt::format("method '{}' is listed twice", name));
    names.push_back(name);
  }
  if (names.empty()) throw InputError("--methods", "no method given");
  return names;
}

MethodRunner::MethodRunner(MethodSettings settings) : settings_(std::move(settings)) {}
MethodRunner::~MethodRunner() = default;

gpu::Renderer& MethodRunner::renderer() {
  if (!renderer_)
    renderer_ = std::make_unique<gpu::Renderer>(gpu::DeviceOptions{settings_.device, kValidation, settings_.disabledFeatures});
  return *renderer_;
}

std::string MethodRunner::deviceName() const { return renderer_ ? renderer_->deviceName() : std::string(); }

gpu::MethodOptions MethodRunner::gpuOptions(const std::string& method, uint32_t measuredFrames) const {
  gpu::MethodOptions options;
  options.method = method;
  options.rebuildEveryFrame = settings_.rtRebuild == "every-frame";
  options.algorithm = settings_.algorithm;
  options.kernel = settings_.kernel;
  // Z-pass is a variant of the stencil methods; the others ignore the flag in a list of methods.
  options.zPass = settings_.zPass && gpu::isStencilMethod(method);
  options.warmupFrames = settings_.warmup;
  options.measuredFrames = measuredFrames;
  return options;
}

void MethodRunner::checkValidation() const {
  if (renderer_ && renderer_->validationErrors() > 0)
    throw std::runtime_error(fmt::format("{} Vulkan validation errors, the first: {}", renderer_->validationErrors(),
                                         renderer_->validationMessages().front()));
}

MethodRendering MethodRunner::render(const std::string& method, const Scene& scene, uint32_t width, uint32_t height) {
  if (method == kCpuReference) return renderRtCpu(scene, width, height);
  gpu::Rendering g = renderer().render(scene, width, height, gpuOptions(method, 3));
  checkValidation();
  MethodRendering r;
  r.gbuffer = std::move(g.gbuffer);
  r.mask = std::move(g.mask);
  r.shaded = std::move(g.shaded);
  for (const auto& [stage, ms] : g.stageMs) r.timeMs[stage] = ms;
  r.device = renderer_->deviceName();
  r.memoryBytes = g.memoryBytes;
  const auto rays = g.stageMs.find("shadow_rays");
  if (rays != g.stageMs.end()) {
    for (const uint32_t t : r.gbuffer.triangle) r.shadowRays += t != GBuffer::kNoHit;
    r.shadowRaysPerSecond = rays->second > 0.0 ? double(r.shadowRays) / (rays->second * 1e-3) : 0.0;
  }
  return r;
}

gpu::PathTimes MethodRunner::renderPath(const std::string& method, const Scene& scene, uint32_t width, uint32_t height,
                                        const std::vector<Camera>& cameras, uint32_t repeat) {
  gpu::PathTimes times;
  if (method == kCpuReference) {
    // The CPU reference has no warm-up state to discard beyond its BVH, built once.
    Progress progress(method, uint64_t(cameras.size()) * repeat);
    const EmbreeScene embree(scene);
    times.memoryBytes[method] = 0;
    for (const Camera& camera : cameras) {
      std::map<std::string, double> sums;
      for (uint32_t r = 0; r < repeat; ++r) {
        const Timer gbufferTimer;
        const GBuffer gbuffer = traceGBuffer(embree, scene, camera, width, height);
        sums["gbuffer"] += gbufferTimer.milliseconds();
        ShadowTraceStats stats;
        traceShadowMask(embree, gbuffer, scene.light, &stats);
        sums["shadow"] += stats.seconds * 1e3;
        progress.advance();
      }
      for (auto& [stage, ms] : sums) ms /= repeat;
      sums["total"] = sums["gbuffer"] + sums["shadow"];
      times.frameStageMs.push_back(sums);
    }
    progress.finish();
    return times;
  }
  const gpu::MethodOptions options = gpuOptions(method, 1);
  Progress progress(method, options.warmupFrames + uint64_t(cameras.size()) * repeat);
  times = renderer().renderPath(scene, width, height, options, cameras, repeat,
                                [&](uint32_t, uint32_t) { progress.advance(); });
  progress.finish();
  checkValidation();
  return times;
}

}  // namespace sombra::cli

#include "method_runner.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "sombra/gpu/stages.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/progress.hpp"

namespace sombra::cli {
namespace {

// Validation layers are on in debug builds; any error they report fails the command.
#ifdef NDEBUG
constexpr bool kValidation = false;
#else
constexpr bool kValidation = true;
#endif

}  // namespace

bool MethodSettings::given(gpu::MethodOption option) const {
  const auto flag = flags.find(option);
  return flag != flags.end() && flag->second->count() > 0;
}

void addMethodOptions(CLI::App& command, MethodSettings& s) {
  command.add_option("--device", s.device, "GPU methods: use the Vulkan device whose name contains this");
  for (const gpu::OptionSchema& schema : gpu::methodOptionSchemas()) {
    std::string& value = s.values[schema.option];
    value = schema.defaultValue;
    const std::string help =
        schema.choices.empty() ? schema.help : fmt::format("{} ({})", schema.help, fmt::join(schema.choices, " | "));
    CLI::Option* option = command.add_option(schema.flag, value, help);
    if (!schema.choices.empty()) option->check(CLI::IsMember(schema.choices));
    if (!schema.valueName.empty()) option->type_name(schema.valueName);
    if (!value.empty()) option->capture_default_str();
    s.flags[schema.option] = option;
  }
  command.add_option("--disable-feature", s.disabledFeatures,
                     fmt::format("Treat a device feature as missing ({})", fmt::join(gpu::deviceFeatureNames(), ", ")));
  command.add_option("--warmup", s.warmup, "GPU methods: frames rendered first and not timed")->capture_default_str();
}

const std::vector<std::string>& allMethodNames() { return gpu::methodNames(); }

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

MethodRunner::MethodRunner(MethodSettings settings, const std::vector<std::string>& methods, gpu::Renderer* renderer)
    : settings_(std::move(settings)), shared_(renderer) {
  for (const gpu::OptionSchema& schema : gpu::methodOptionSchemas()) {
    if (!settings_.given(schema.option)) continue;
    const bool taken = std::any_of(methods.begin(), methods.end(), [&](const std::string& m) {
      return gpu::findMethod(m).takes(schema.option);
    });
    if (!taken)
      throw InputError(schema.flag,
                       fmt::format("{} {} {} {}", methods.size() == 1 ? "method" : "none of the methods",
                                   fmt::join(methods, ", "), methods.size() == 1 ? "does not take" : "take", schema.flag));
  }
  // Values that are no value of their option fail before anything is loaded or rendered.
  for (const std::string& method : methods)
    if (gpu::findMethod(method).onDevice) gpuOptions(method, 1);
}
MethodRunner::~MethodRunner() = default;

gpu::Renderer& MethodRunner::renderer() {
  if (shared_) return *shared_;
  if (!renderer_)
    renderer_ = std::make_unique<gpu::Renderer>(gpu::DeviceOptions{settings_.device, kValidation, settings_.disabledFeatures});
  return *renderer_;
}

std::string MethodRunner::deviceName() const {
  return activeRenderer() ? activeRenderer()->deviceName() : std::string();
}
std::string MethodRunner::driverName() const {
  return activeRenderer() ? activeRenderer()->driverName() : std::string();
}

gpu::MethodOptions MethodRunner::gpuOptions(const std::string& method, uint32_t measuredFrames) const {
  // In a list of methods each gets the options it takes; the others keep their defaults.
  const gpu::MethodTraits& traits = gpu::findMethod(method);
  gpu::MethodOptions options;
  options.method = traits.method;
  for (const auto& [option, value] : settings_.values)
    if (traits.takes(option)) gpu::setOptionValue(options, option, value);
  options.warmupFrames = settings_.warmup;
  options.measuredFrames = measuredFrames;
  options.timing = settings_.timing;
  options.workCounters = settings_.workCounters;
  return options;
}

void MethodRunner::checkValidation() const {
  const gpu::Renderer* active = activeRenderer();
  if (active && active->validationErrors() > 0)
    throw std::runtime_error(fmt::format("{} Vulkan validation errors, the first: {}", active->validationErrors(),
                                         active->validationMessages().front()));
}

std::unique_ptr<ShadowBackend> MethodRunner::backend(const std::string& method, const Scene& scene, uint32_t width,
                                                     uint32_t height, uint32_t measuredFrames) {
  const gpu::MethodOptions options = gpuOptions(method, measuredFrames);
  return openShadowBackend(gpu::findMethod(method).onDevice ? &renderer() : nullptr, scene, width, height, options);
}

MethodRendering MethodRunner::render(const std::string& method, const Scene& scene,
                                     const std::vector<glm::vec4>& lights, uint32_t width, uint32_t height) {
  const gpu::MethodTraits& traits = gpu::findMethod(method);
  gpu::Rendering g = backend(method, scene, width, height, 3)->render(gpu::FrameView{scene.camera, lights});
  checkValidation();
  MethodRendering r;
  r.gbuffer = std::move(g.gbuffer);
  r.masks = std::move(g.masks);
  r.redecidedPixels = std::move(g.redecidedPixels);
  r.shaded = std::move(g.shaded);
  for (const auto& [stage, ms] : g.stageMs) r.timeMs[stage] = ms;
  r.device = methodDevice(traits, traits.onDevice ? renderer().deviceName() : std::string());
  r.memoryBytes = g.memoryBytes;
  if (traits.onDevice) {
    const gpu::DeviceStatistics statistics = renderer().deviceStatistics();
    r.deviceStatistics = {{"memory_blocks", statistics.memoryBlocks},
                          {"memory_block_bytes", statistics.memoryBlockBytes},
                          {"pipelines_created", statistics.pipelinesCreated},
                          {"pipeline_cache_hits", statistics.pipelineCacheHits},
                          {"pipelines_shared", statistics.pipelinesShared},
                          {"pipeline_cache_file", statistics.pipelineCacheFile},
                          {"pipeline_cache_loaded", statistics.pipelineCacheLoaded}};
  }
  // The ray-traced methods trace one shadow ray per surface sample and light.
  const auto rays = g.stageMs.find(traits.onDevice ? gpu::stage::kShadowRays : gpu::stage::kShadow);
  if (rays != g.stageMs.end()) {
    for (const uint32_t t : r.gbuffer.triangle) r.shadowRays += (t != GBuffer::kNoHit) * lights.size();
    r.shadowRaysPerSecond = rays->second > 0.0 ? double(r.shadowRays) / (rays->second * 1e-3) : 0.0;
  }
  return r;
}

gpu::PathTimes MethodRunner::renderPath(const std::string& method, const Scene& scene,
                                        const std::vector<glm::vec4>& lights, uint32_t width, uint32_t height,
                                        const std::vector<Camera>& cameras, uint32_t repeat) {
  const bool onDevice = gpu::findMethod(method).onDevice;
  const std::unique_ptr<ShadowBackend> path = backend(method, scene, width, height, 1);
  Progress progress(method, (onDevice ? settings_.warmup : 0) + uint64_t(cameras.size()) * repeat);
  std::vector<gpu::FrameView> frames;
  for (const Camera& camera : cameras) frames.push_back({camera, lights});
  const gpu::PathTimes times = path->renderPath(frames, repeat, [&](uint32_t, uint32_t) { progress.advance(); });
  progress.finish();
  checkValidation();
  return times;
}

gpu::PathTimes MethodRunner::renderAnimation(
    const std::string& method, const Scene& scene, const std::vector<glm::vec4>& lights, uint32_t width,
    uint32_t height, const std::vector<Camera>& cameras,
    const std::function<std::vector<glm::vec3>(uint32_t frame)>& positions, uint32_t repeat, uint32_t checkEvery,
    const std::function<void(uint32_t frame, const MethodRendering&)>& check) {
  const bool onDevice = gpu::findMethod(method).onDevice;
  const uint32_t warmup = onDevice ? settings_.warmup : 0;
  // Warm-up frames once, from frame 0, then one rendering per call.
  settings_.warmup = 0;
  std::unique_ptr<ShadowBackend> path;
  try {
    path = backend(method, scene, width, height, 1);
  } catch (...) {
    settings_.warmup = warmup;
    throw;
  }
  settings_.warmup = warmup;
  Progress progress(method, warmup + uint64_t(cameras.size()) * repeat);
  for (uint32_t frame = 0; frame < warmup; ++frame) {
    path->recycle(path->render({cameras.front(), lights}));
    progress.advance();
  }
  gpu::PathTimes times;
  for (uint32_t frame = 0; frame < cameras.size(); ++frame) {
    path->updatePositions(positions(frame));
    std::map<std::string, double> sums;
    double redecided = 0.0;
    for (uint32_t k = 0; k < repeat; ++k) {
      gpu::Rendering r = path->render({cameras[frame], lights});
      // The move's stages come with the first repeat only: they count once per frame.
      for (const auto& [stage, ms] : r.stageMs)
        sums[stage] += stage == gpu::stage::kUpdate || stage == gpu::stage::kUpdateSetUp ? ms * repeat : ms;
      for (const uint64_t n : r.redecidedPixels) redecided += double(n);
      times.memoryBytes = r.memoryBytes;
      if (k == 0 && checkEvery > 0 && frame % checkEvery == 0) {
        MethodRendering checked;
        checked.gbuffer = std::move(r.gbuffer);
        checked.masks = std::move(r.masks);
        checked.redecidedPixels = std::move(r.redecidedPixels);
        checked.shaded = std::move(r.shaded);
        check(frame, checked);
      } else {
        path->recycle(std::move(r));
      }
      progress.advance();
    }
    for (auto& [stage, ms] : sums) ms /= repeat;
    times.frameStageMs.push_back(std::move(sums));
    times.frameCounts.push_back({{"redecided_pixels", redecided / repeat}});
  }
  progress.finish();
  checkValidation();
  return times;
}

}  // namespace sombra::cli

#include "method_runner.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "sombra/gpu/stages.hpp"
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

// The reference's shadow rays of every light, their times summed in "shadow" and, with several
// lights, kept per light as the GPU methods keep theirs.
std::vector<std::vector<uint8_t>> traceLights(const EmbreeScene& embree, const GBuffer& gbuffer,
                                              const std::vector<glm::vec4>& lights,
                                              std::map<std::string, double>& timeMs, ShadowTraceStats& total) {
  std::vector<std::vector<uint8_t>> masks;
  for (uint32_t light = 0; light < lights.size(); ++light) {
    ShadowTraceStats stats;
    masks.push_back(traceShadowMask(embree, gbuffer, lights[light], &stats));
    timeMs["shadow"] += stats.seconds * 1e3;
    if (lights.size() > 1) timeMs[gpu::stage::shadowOfLight(light)] += stats.seconds * 1e3;
    total.rays += stats.rays;
    total.seconds += stats.seconds;
  }
  total.raysPerSecond = total.seconds > 0.0 ? double(total.rays) / total.seconds : 0.0;
  return masks;
}

MethodRendering renderRtCpu(const Scene& scene, const std::vector<glm::vec4>& lights, uint32_t width,
                            uint32_t height) {
  MethodRendering r;
  const EmbreeScene embree(scene);
  std::map<std::string, double> timeMs;
  timeMs["bvh_build"] = embree.buildSeconds() * 1e3;
  const Timer timer;
  r.gbuffer = traceGBuffer(embree, scene, scene.camera, width, height);
  timeMs["gbuffer"] = timer.milliseconds();
  ShadowTraceStats stats;
  r.masks = traceLights(embree, r.gbuffer, lights, timeMs, stats);
  r.timeMs = timeMs;
  r.shadowRays = stats.rays;
  r.shadowRaysPerSecond = stats.raysPerSecond;
  r.shaded = shadeScene(scene, r.gbuffer, r.masks, lights);
  return r;
}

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

MethodRunner::MethodRunner(MethodSettings settings, const std::vector<std::string>& methods)
    : settings_(std::move(settings)) {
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
  if (!renderer_)
    renderer_ = std::make_unique<gpu::Renderer>(gpu::DeviceOptions{settings_.device, kValidation, settings_.disabledFeatures});
  return *renderer_;
}

std::string MethodRunner::deviceName() const { return renderer_ ? renderer_->deviceName() : std::string(); }
std::string MethodRunner::driverName() const { return renderer_ ? renderer_->driverName() : std::string(); }

gpu::MethodOptions MethodRunner::gpuOptions(const std::string& method, uint32_t measuredFrames) const {
  // In a list of methods each gets the options it takes; the others keep their defaults.
  const gpu::MethodTraits& traits = gpu::findMethod(method);
  gpu::MethodOptions options;
  options.method = method;
  for (const auto& [option, value] : settings_.values)
    if (traits.takes(option)) gpu::setOptionValue(options, option, value);
  options.warmupFrames = settings_.warmup;
  options.measuredFrames = measuredFrames;
  options.timing = settings_.timing;
  return options;
}

void MethodRunner::checkValidation() const {
  if (renderer_ && renderer_->validationErrors() > 0)
    throw std::runtime_error(fmt::format("{} Vulkan validation errors, the first: {}", renderer_->validationErrors(),
                                         renderer_->validationMessages().front()));
}

MethodRendering MethodRunner::render(const std::string& method, const Scene& scene,
                                     const std::vector<glm::vec4>& lights, uint32_t width, uint32_t height) {
  if (!gpu::findMethod(method).onDevice) return renderRtCpu(scene, lights, width, height);
  gpu::Rendering g = renderer().render(scene, width, height, gpuOptions(method, 3), gpu::FrameView{scene.camera, lights});
  checkValidation();
  MethodRendering r;
  r.gbuffer = std::move(g.gbuffer);
  r.masks = std::move(g.masks);
  r.shaded = std::move(g.shaded);
  for (const auto& [stage, ms] : g.stageMs) r.timeMs[stage] = ms;
  r.device = renderer_->deviceName();
  r.memoryBytes = g.memoryBytes;
  const auto rays = g.stageMs.find(gpu::stage::kShadowRays);
  if (rays != g.stageMs.end()) {
    for (const uint32_t t : r.gbuffer.triangle) r.shadowRays += (t != GBuffer::kNoHit) * lights.size();
    r.shadowRaysPerSecond = rays->second > 0.0 ? double(r.shadowRays) / (rays->second * 1e-3) : 0.0;
  }
  return r;
}

gpu::PathTimes MethodRunner::renderPath(const std::string& method, const Scene& scene,
                                        const std::vector<glm::vec4>& lights, uint32_t width, uint32_t height,
                                        const std::vector<Camera>& cameras, uint32_t repeat) {
  gpu::PathTimes times;
  if (!gpu::findMethod(method).onDevice) {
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
        traceLights(embree, gbuffer, lights, sums, stats);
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
  std::vector<gpu::FrameView> frames;
  for (const Camera& camera : cameras) frames.push_back({camera, lights});
  times = renderer().renderPath(scene, width, height, options, frames, repeat,
                                [&](uint32_t, uint32_t) { progress.advance(); });
  progress.finish();
  checkValidation();
  return times;
}

}  // namespace sombra::cli

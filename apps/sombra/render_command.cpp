// sombra render: shadow mask and shaded image of one view, written as PNGs with a JSON report.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "options.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string method = "rt-cpu";
  std::string size = "1280x720";
  std::string out = "out";
  std::string device;               // GPU methods: device name substring
  std::string rtRebuild = "once";   // rt: once | every-frame
  std::string algorithm = "reference-edge";  // cpusv
  std::string kernel = "threads";            // cpusv
  ViewOptions view;
};

// What a method produces for one view: the surface samples, their mask and its costs.
struct Rendering {
  GBuffer gbuffer;
  std::vector<uint8_t> mask;
  nlohmann::json timeMs = nlohmann::json::object();  // per stage, besides scene loading
  uint64_t shadowRays = 0;
  double shadowRaysPerSecond = 0.0;
  // GPU methods only: the device and the bytes each owner's buffers and images take.
  std::string device;
  nlohmann::json memoryBytes;
};

using Method = std::function<Rendering(const Scene&, uint32_t width, uint32_t height, const RenderOptions&)>;

Rendering renderRtCpu(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions&) {
  Rendering r;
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
  return r;
}

// Validation layers are on in debug builds; any error they report fails the command.
#ifdef NDEBUG
constexpr bool kValidation = false;
#else
constexpr bool kValidation = true;
#endif

// The GPU methods on the Vulkan renderer: warm-up frames, then mean stage times over measured ones.
Rendering renderGpu(const Scene& scene, uint32_t width, uint32_t height, const RenderOptions& o) {
  if (o.rtRebuild != "once" && o.rtRebuild != "every-frame")
    throw InputError("--rt-rebuild", fmt::format("expected once or every-frame, got '{}'", o.rtRebuild));
  gpu::Renderer renderer(gpu::DeviceOptions{o.device, kValidation});
  gpu::MethodOptions options;
  options.method = o.method;
  options.rebuildEveryFrame = o.rtRebuild == "every-frame";
  options.algorithm = o.algorithm;
  options.kernel = o.kernel;
  gpu::Rendering g = renderer.render(scene, width, height, options);
  if (renderer.validationErrors() > 0)
    throw std::runtime_error(fmt::format("{} Vulkan validation errors, the first: {}", renderer.validationErrors(),
                                         renderer.validationMessages().front()));
  Rendering r;
  r.gbuffer = std::move(g.gbuffer);
  r.mask = std::move(g.mask);
  for (const auto& [stage, ms] : g.stageMs) r.timeMs[stage] = ms;
  r.device = renderer.deviceName();
  r.memoryBytes = g.memoryBytes;
  const auto rays = g.stageMs.find("shadow_rays");
  if (rays != g.stageMs.end()) {
    for (const uint32_t t : r.gbuffer.triangle) r.shadowRays += t != GBuffer::kNoHit;
    r.shadowRaysPerSecond = rays->second > 0.0 ? double(r.shadowRays) / (rays->second * 1e-3) : 0.0;
  }
  return r;
}

const std::map<std::string, Method>& methods() {
  static const std::map<std::string, Method> all = [] {
    std::map<std::string, Method> m = {{"rt-cpu", renderRtCpu}};
    for (const std::string& name : gpu::methodNames()) m[name] = renderGpu;
    return m;
  }();
  return all;
}

const Method& findMethod(const std::string& name) {
  const auto found = methods().find(name);
  if (found != methods().end()) return found->second;
  std::string available;
  for (const auto& [known, method] : methods()) available += (available.empty() ? "" : ", ") + known;
  throw InputError("--method", fmt::format("unknown method '{}'; available: {}", name, available));
}

void parseSize(const std::string& text, uint32_t& width, uint32_t& height) {
  const size_t x = text.find('x');
  const auto number = [&](const std::string& part) -> uint32_t {
    if (part.empty() || part.size() > 5 || part.find_first_not_of("0123456789") != std::string::npos) return 0;
    return uint32_t(std::stoul(part));
  };
  width = x == std::string::npos ? 0 : number(text.substr(0, x));
  height = x == std::string::npos ? 0 : number(text.substr(x + 1));
  if (width == 0 || height == 0 || width > 16384 || height > 16384)
    throw InputError("--size", fmt::format("expected WxH with 1 <= W, H <= 16384, got '{}'", text));
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  if (!file.flush()) throw InputError(path.string(), "cannot write file");
}

void runRender(const RenderOptions& o) {
  const Method& method = findMethod(o.method);
  uint32_t width = 0, height = 0;
  parseSize(o.size, width, height);
  const std::filesystem::path dir(o.out);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(o.out, "cannot create output directory: " + error.message());

  const Timer loadTimer;
  Scene scene = loadScene(o.scene);
  applyView(o.view, scene);
  const double loadMs = loadTimer.milliseconds();

  const Rendering r = method(scene, width, height, o);
  uint64_t surface = 0, lit = 0;
  for (size_t i = 0; i < r.mask.size(); ++i) {
    if (r.gbuffer.triangle[i] == GBuffer::kNoHit) continue;
    ++surface;
    lit += r.mask[i];
  }
  const double litFraction = surface > 0 ? double(lit) / double(surface) : 1.0;

  writePng((dir / "shaded.png").string(), shadeScene(scene, r.gbuffer, r.mask));
  writePng((dir / "mask.png").string(), maskImage(width, height, r.mask));
  nlohmann::json timeMs = r.timeMs;
  timeMs["load"] = loadMs;
  nlohmann::json report = {
      {"scene", scene.name},
      {"method", o.method},
      {"size", {width, height}},
      {"light", toJson(scene.light)},
      {"camera",
       {{"position", toJson(scene.camera.position)},
        {"direction", toJson(scene.camera.direction)},
        {"up", toJson(scene.camera.up)},
        {"fov_y_degrees", scene.camera.fovYDegrees}}},
      {"triangles", scene.triangles.size()},
      {"time_ms", timeMs},
      {"shadow_rays", r.shadowRays},
      {"shadow_rays_per_second", r.shadowRaysPerSecond},
      {"surface_pixels", surface},
      {"lit_fraction", litFraction},  // of the surface pixels
      {"mask_checksum", fmt::format("{:016x}", maskChecksum(r.mask))},
  };
  if (!r.device.empty()) {
    report["device"] = r.device;
    report["memory_bytes"] = r.memoryBytes;
  }
  writeText(dir / "render.json", report.dump(2) + "\n");

  std::string stages;
  for (const auto& [stage, ms] : r.timeMs.items()) stages += fmt::format(", {} {:.1f} ms", stage, ms.get<double>());
  // Stencil methods trace no rays: a rate of 0 would read as a measurement.
  const std::string rays = r.shadowRays > 0 ? fmt::format(", {:.1f} M shadow rays/s", r.shadowRaysPerSecond * 1e-6) : "";
  fmt::print("{} {} {}x{}: {} triangles, {:.1f}% of {} surface pixels lit{}{} -> {}\n", o.method, scene.name, width,
             height, scene.triangles.size(), 100.0 * litFraction, surface, rays, stages, dir.string());
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd =
      app.add_subcommand("render", "Shadow mask and shaded image of a view: shaded.png, mask.png, render.json");
  cmd->add_option("scene", options->scene, "Scene file or procedural spec (spheres:NxM, cube-edge, default, ...)")
      ->required();
  cmd->add_option("--method", options->method,
                  "Shadow method: rt-cpu (exact, Embree ray tracing), rt (Vulkan ray query), cssv (compute-shader "
                  "silhouette), cpusv (CPU silhouette); cssv and cpusv draw z-fail stencil shadow volumes")
      ->capture_default_str();
  cmd->add_option("--device", options->device, "GPU methods: use the Vulkan device whose name contains this");
  cmd->add_option("--rt-rebuild", options->rtRebuild, "rt: build the acceleration structures once or every-frame")
      ->capture_default_str();
  cmd->add_option("--algorithm", options->algorithm, "cpusv: silhouette algorithm naive | robust3 | reference-edge")
      ->capture_default_str();
  cmd->add_option("--kernel", options->kernel, "cpusv: silhouette kernel scalar | simd | threads")
      ->capture_default_str();
  cmd->add_option("--size", options->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--out", options->out, "Output directory, created if missing")->capture_default_str();
  addLightOption(*cmd, options->view);
  addCameraOptions(*cmd, options->view);
  cmd->callback([options] { runRender(*options); });
}

}  // namespace sombra::cli

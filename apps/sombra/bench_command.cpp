// sombra bench: methods timed along a camera flythrough (keyframe file or orbit), one CSV row per
// frame and method with every stage's time, and a JSON summary of the shadow-mask time.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "method_runner.hpp"
#include "options.hpp"
#include "sombra/scene/camera_path.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra::cli {
namespace {

struct BenchOptions {
  std::string scene;
  ImportOptions import;
  std::string methods;
  std::string flythrough;
  bool orbit = false;
  uint32_t frames = 30;
  uint32_t repeat = 1;
  std::string size = "1280x720";
  std::string csv = "out/bench.csv";
  std::string json;  // default: the CSV's path with .json
  MethodSettings settings;
  ViewOptions view;
};

struct Summary {
  double mean = 0, median = 0, p95 = 0, min = 0, max = 0;
};

Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (const double v : values) sum += v;
  const size_t n = values.size();
  s.mean = sum / double(n);
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  // Nearest rank.
  s.p95 = values[size_t(std::ceil(0.95 * double(n))) - 1];
  s.min = values.front();
  s.max = values.back();
  return s;
}

void runBench(const BenchOptions& o) {
  const std::vector<std::string> methods = parseMethodList(o.methods);
  MethodRunner runner(o.settings, methods);
  if (!o.flythrough.empty() && o.orbit) throw InputError("--orbit", "give either --flythrough or --orbit");
  if (o.frames == 0) throw InputError("--frames", "at least one frame is needed");
  if (o.repeat == 0) throw InputError("--repeat", "every frame must be rendered at least once");
  uint32_t width = 0, height = 0;
  parseSize(o.size, width, height);
  Scene scene = loadScene(o.scene, o.import);
  const std::vector<glm::vec4> lights = applyView(o.view, scene);
  const std::vector<Camera> cameras = o.flythrough.empty()
                                          ? orbitPath(scene.bounds(), o.frames, scene.camera.fovYDegrees)
                                          : catmullRomPath(loadKeyframes(o.flythrough), o.frames, scene.camera.fovYDegrees);
  const std::filesystem::path csvPath(o.csv);
  if (csvPath.has_parent_path()) createOutputDirectory(csvPath.parent_path().string());
  const std::string jsonPath = o.json.empty() ? std::filesystem::path(o.csv).replace_extension(".json").string() : o.json;
  if (std::filesystem::path(jsonPath).has_parent_path())
    createOutputDirectory(std::filesystem::path(jsonPath).parent_path().string());

  std::map<std::string, gpu::PathTimes> times;
  std::set<std::string> stages, counts;
  for (const std::string& method : methods) {
    times[method] = runner.renderPath(method, scene, lights, width, height, cameras, o.repeat);
    for (const auto& frame : times[method].frameStageMs)
      for (const auto& [stage, ms] : frame) stages.insert(stage);
    for (const auto& frame : times[method].frameCounts)
      for (const auto& [name, count] : frame) counts.insert(name);
  }

  std::string csv = "frame,method";
  for (const std::string& stage : stages) csv += "," + stage + "_ms";
  for (const std::string& name : counts) csv += "," + name;
  csv += ",memory_bytes\n";
  for (uint32_t frame = 0; frame < cameras.size(); ++frame)
    for (const std::string& method : methods) {
      csv += fmt::format("{},{}", frame, method);
      const auto& ms = times[method].frameStageMs[frame];
      for (const std::string& stage : stages) {
        const auto found = ms.find(stage);
        csv += found == ms.end() ? "," : fmt::format(",{:.4f}", found->second);
      }
      const gpu::PathTimes& t = times[method];
      // CPU methods count nothing.
      const std::map<std::string, double> none;
      const std::map<std::string, double>& frameCounts = frame < t.frameCounts.size() ? t.frameCounts[frame] : none;
      for (const std::string& name : counts) {
        const auto found = frameCounts.find(name);
        csv += found == frameCounts.end() ? "," : fmt::format(",{:g}", found->second);
      }
      const auto memory = t.memoryBytes.find(method);
      csv += fmt::format(",{}\n", memory == t.memoryBytes.end() ? 0 : memory->second);
    }
  writeText(o.csv, csv);

  nlohmann::json summary = nlohmann::json::object();
  fmt::print("{:<26} {:>10} {:>10} {:>10} {:>10} {:>10} {:>12}\n", "shadow mask ms", "mean", "median", "p95", "min",
             "max", "memory MB");
  for (const std::string& method : methods) {
    std::vector<double> shadow;
    std::map<std::string, double> stageSums;
    for (const auto& frame : times[method].frameStageMs) {
      shadow.push_back(frame.count("shadow") ? frame.at("shadow") : 0.0);
      for (const auto& [stage, ms] : frame) stageSums[stage] += ms;
    }
    for (auto& [stage, sum] : stageSums) sum /= double(cameras.size());
    const Summary s = summarize(shadow);
    uint64_t bytes = 0;
    for (const auto& [owner, b] : times[method].memoryBytes) bytes += owner == method ? b : 0;
    summary[method] = {{"shadow_ms", {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"min", s.min}, {"max", s.max}}},
                       {"stage_mean_ms", stageSums},
                       {"memory_bytes", times[method].memoryBytes},
                       {"device", !gpu::findMethod(method).onDevice ? std::string("CPU (Embree)") : runner.deviceName()}};
    fmt::print("{:<26} {:>10.3f} {:>10.3f} {:>10.3f} {:>10.3f} {:>10.3f} {:>12.1f}\n", method, s.mean, s.median, s.p95,
               s.min, s.max, double(bytes) / 1e6);
  }
  nlohmann::json report = viewJson(scene, lights);
  report.erase("camera");  // the path's cameras replace the scene's
  report.update({{"scene", scene.name},
                           {"size", {width, height}},
                           {"path", o.flythrough.empty() ? std::string("orbit") : o.flythrough},
                           {"frames", cameras.size()},
                           {"repeat", o.repeat},
                           {"warmup", o.settings.warmup},
                           {"zpass", o.settings.zPass},
                           {"volume_counter", o.settings.values.at(gpu::MethodOption::VolumeCounter)},
                           {"device", runner.deviceName()},
                           {"methods", summary}});
  writeText(jsonPath, report.dump(2) + "\n");
  fmt::print("{} frames x {} repeats -> {}, {}\n", cameras.size(), o.repeat, o.csv, jsonPath);
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time methods along a camera path: a CSV row per frame and method (every stage in ms) and a JSON summary");
  cmd->add_option("scene", options->scene, "Scene file or procedural spec")->required();
  addImportOptions(*cmd, options->import);
  cmd->add_option("--methods", options->methods, fmt::format("Comma-separated methods: {}", fmt::join(allMethodNames(), ", ")))
      ->required();
  cmd->add_option("--flythrough", options->flythrough,
                  "Keyframe file: one x,y,z,vx,vy,vz,ux,uy,uz per line, Catmull-Rom between them");
  cmd->add_flag("--orbit", options->orbit, "Orbit around the scene bounds (the default without --flythrough)");
  cmd->add_option("--frames", options->frames, "Frames along the path")->capture_default_str();
  cmd->add_option("--repeat", options->repeat, "Renders of every frame (times are their mean)")->capture_default_str();
  cmd->add_option("--size", options->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--csv", options->csv, "Per-frame CSV output")->capture_default_str();
  cmd->add_option("--json", options->json, "Summary JSON output (default: the CSV path with .json)");
  addMethodOptions(*cmd, options->settings);
  addLightOption(*cmd, options->view);
  cmd->add_option("--fov", options->view.fov, "Vertical field of view in degrees")->check(CLI::Range(1.0f, 170.0f));
  cmd->callback([options] { runBench(*options); });
}

}  // namespace sombra::cli

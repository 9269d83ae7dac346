// sombra methods: every shadow method with its traits, and whether this machine's Vulkan device
// runs it, decided from the features its traits require (a method that cannot run names them).
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "method_runner.hpp"
#include "methods_command.hpp"
#include "sombra/gpu/light_grid_coverage.hpp"
#include "sombra/util/error.hpp"

namespace sombra::cli {
namespace {

// What ofts' --ofts-coverage raster runs on the device, or why it cannot.
std::string rasterCoverage(const gpu::Renderer& renderer) {
  try {
    return renderer.oftsCoverage("raster");
  } catch (const UnsupportedError& e) {
    return std::string("cannot run: ") + e.what();
  }
}

struct MethodsOptions {
  bool json = false;
  bool runnable = false;
  std::string device;
  std::vector<std::string> disabledFeatures;
};

void runMethods(const MethodsOptions& o) {
  const gpu::Renderer renderer(gpu::DeviceOptions{o.device, false, o.disabledFeatures});
  const nlohmann::json report = methodsReport(renderer);
  std::vector<std::string> runs;
  for (const nlohmann::json& method : report["methods"]) {
    if (method["runs"].get<bool>()) runs.push_back(method["method"].get<std::string>());
    if (!o.json && !o.runnable)
      fmt::print("{:<26} {:<21} {:<8} {}\n", method["method"].get<std::string>(), method["family"].get<std::string>(),
                 method["precise"].get<bool>() ? "precise" : "approx",
                 method["runs"].get<bool>()
                     ? std::string("runs")
                     : fmt::format("cannot run: needs {}",
                                   fmt::join(method["missing_features"].get<std::vector<std::string>>(), ", ")));
  }
  if (o.runnable) fmt::print("{}\n", fmt::join(runs, ","));
  if (o.json)
    fmt::print("{}\n", report.dump(2));
  else if (!o.runnable)
    fmt::print("device: {}\nlight-space grid coverage (dpm): {}\nofts coverage (--ofts-coverage auto): {}\n",
               report["device"].get<std::string>(), report["light_grid_coverage"].get<std::string>(),
               report["ofts_coverage"].get<std::string>());
}

}  // namespace

nlohmann::json methodsReport(const gpu::Renderer& renderer) {
  nlohmann::json methods = nlohmann::json::array();
  for (const gpu::MethodTraits& method : gpu::methodTraits()) {
    std::vector<std::string> missing;
    if (method.onDevice)
      for (const gpu::DeviceFeature f : renderer.missingFeatures(method)) missing.emplace_back(gpu::featureName(f));
    std::vector<std::string> options, features;
    for (const gpu::MethodOption option : method.options) options.push_back(gpu::optionSchema(option).flag);
    for (const gpu::DeviceFeature f : method.features) features.emplace_back(gpu::featureName(f));
    methods.push_back({{"method", method.name},
                       {"family", gpu::familyName(method.family)},
                       {"precise", method.precise},
                       {"on_device", method.onDevice},
                       {"stencil", method.stencil()},
                       {"features", features},
                       {"options", options},
                       {"runs", missing.empty()},
                       {"missing_features", missing}});
  }
  // What ofts' --ofts-coverage auto and raster run on this device.
  return {{"device", renderer.deviceName()},
          {"light_grid_coverage", gpu::lightGridCoveragePath()},
          {"ofts_coverage", fmt::format("{}; raster: {}", renderer.oftsCoverage("auto"), rasterCoverage(renderer))},
          {"methods", methods}};
}

void addMethodsCommand(CLI::App& app) {
  auto options = std::make_shared<MethodsOptions>();
  CLI::App* cmd = app.add_subcommand("methods", "Every shadow method, its traits and whether this device runs it");
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->add_flag("--runnable", options->runnable, "Print only the methods that run, comma-separated");
  cmd->add_option("--device", options->device, "Use the Vulkan device whose name contains this");
  cmd->add_option("--disable-feature", options->disabledFeatures,
                  fmt::format("Treat a device feature as missing ({})", fmt::join(gpu::deviceFeatureNames(), ", ")));
  cmd->callback([options] { runMethods(*options); });
}

}  // namespace sombra::cli

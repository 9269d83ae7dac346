// sombra methods: every shadow method, and whether this machine's Vulkan device runs it (each is
// set up and renders one tiny frame; one that cannot says which feature it lacks).
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "method_runner.hpp"
#include "options.hpp"
#include "sombra/scene/load.hpp"

namespace sombra::cli {
namespace {

struct MethodsOptions {
  bool json = false;
  bool runnable = false;
  MethodSettings settings;
};

void runMethods(MethodsOptions o) {
  o.settings.warmup = 0;
  const Scene probe = loadScene("cube-edge");
  MethodRunner runner(o.settings);
  nlohmann::json report = nlohmann::json::array();
  std::vector<std::string> runs;
  for (const std::string& method : allMethodNames()) {
    std::string problem;
    try {
      runner.render(method, probe, 16, 16);
      runs.push_back(method);
    } catch (const std::runtime_error& e) {
      problem = e.what();
    }
    report.push_back({{"method", method},
                      {"stencil", gpu::isStencilMethod(method)},
                      {"runs", problem.empty()},
                      {"problem", problem}});
    if (!o.json && !o.runnable)
      fmt::print("{:<26} {}\n", method, problem.empty() ? std::string("runs") : "cannot run: " + problem);
  }
  if (o.runnable) fmt::print("{}\n", fmt::join(runs, ","));
  if (o.json)
    fmt::print("{}\n", nlohmann::json{{"device", runner.deviceName()}, {"methods", report}}.dump(2));
  else if (!o.runnable)
    fmt::print("device: {}\n", runner.deviceName());
}

}  // namespace

void addMethodsCommand(CLI::App& app) {
  auto options = std::make_shared<MethodsOptions>();
  CLI::App* cmd = app.add_subcommand("methods", "Every shadow method and whether this device runs it");
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->add_flag("--runnable", options->runnable, "Print only the methods that run, comma-separated");
  addMethodOptions(*cmd, options->settings);
  cmd->callback([options] { runMethods(*options); });
}

}  // namespace sombra::cli

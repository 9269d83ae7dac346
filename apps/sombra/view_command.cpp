// sombra view: a window on the renderer (GLFW + Dear ImGui, presenting through a swapchain), with
// the method picker, overlays, camera and light controls, and screenshots for scripts.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "method_runner.hpp"
#include "options.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"
#include "view/viewer.hpp"
#include "view/window.hpp"

namespace sombra::cli {
namespace {

struct ViewCommandOptions {
  std::string scene;
  ImportOptions import;
  std::string method = "rt";
  std::string size = "512x384";
  MethodSettings settings;
  ViewOptions view;
  std::vector<std::string> overlays;
  bool hidePanel = false;
  bool paused = false;
  bool validation = false;
  view::ViewerOptions viewer;
};

void runView(ViewCommandOptions& o) {
  gpu::findMethod(o.method);
  // Rejects options the method does not take and values that are none of an option's.
  MethodRunner check(o.settings, {o.method});
  view::ViewerOptions viewer = o.viewer;
  parseSize(o.size, viewer.width, viewer.height);
  if (o.viewer.frames == 0 && !o.viewer.screenshot.empty())
    throw InputError("--screenshot", "give --frames N: the screenshot is written after N frames");
  if (viewer.pathFrames == 0) throw InputError("--path-frames", "a flythrough needs at least one frame");
  std::vector<std::string> overlayNames;
  for (size_t i = 0; i < size_t(view::Overlay::Count); ++i) overlayNames.emplace_back(view::overlayName(view::Overlay(i)));
  for (const std::string& name : o.overlays) {
    const auto found = std::find(overlayNames.begin(), overlayNames.end(), name);
    if (found == overlayNames.end())
      throw InputError("--overlay", fmt::format("unknown overlay '{}'; available: {}", name, fmt::join(overlayNames, ", ")));
    viewer.state.overlays[size_t(found - overlayNames.begin())] = true;
  }
  view::requireDisplay();
  Scene scene = loadScene(o.scene, o.import);
  // Of the rest positions, before --time moves them.
  viewer.animation = SceneAnimation::of(scene);
  applySingleLightView(o.view, scene, "view");
  viewer.state.time = o.view.time;
  viewer.state.playing = viewer.animation && !o.paused;
  viewer.state.method = o.method;
  viewer.state.values = o.settings.values;
  viewer.state.light = scene.light;
  viewer.state.showPanel = !o.hidePanel;
  viewer.device = view::PresenterOptions{o.settings.device, o.settings.disabledFeatures, o.validation};
  view::runViewer(std::move(scene), viewer);
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto options = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Window on the renderer: method picker and options, stage times, overlays, fly/orbit camera, light handle");
  cmd->add_option("scene", options->scene, "Scene file or procedural spec")->required();
  addImportOptions(*cmd, options->import);
  cmd->add_option("--method", options->method, fmt::format("Shadow method to start with: {}", fmt::join(allMethodNames(), ", ")))
      ->capture_default_str();
  cmd->add_option("--size", options->size, "Window size WxH")->capture_default_str();
  addMethodOptions(*cmd, options->settings);
  addLightOption(*cmd, options->view);
  addCameraOptions(*cmd, options->view);
  addTimeOption(*cmd, options->view);
  cmd->add_option("--frame-time", options->viewer.frameTime,
                  "Seconds of an animated scene's motion per frame while it plays (0: as the wall clock runs)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_flag("--paused", options->paused, "Start an animated scene paused (P or the panel plays it)");
  cmd->add_flag("--validation", options->validation,
                "Vulkan validation layer (synchronization included) on the one device; any error fails the command");
  cmd->add_option("--overlay", options->overlays,
                  "Overlay to start with, repeatable: silhouette (edges by multiplicity), volume (shadow-volume sides), "
                  "difference (against the exact reference), octree (hssv: the light's voxel and its path), faces "
                  "(cube: the face each sample looks up)");
  cmd->add_option("--flythrough", options->viewer.flythrough,
                  "Keyframe file to play (as bench --flythrough reads), looping");
  cmd->add_option("--path-frames", options->viewer.pathFrames, "Frames along the flythrough")->capture_default_str();
  cmd->add_option("--record", options->viewer.record, "Keyframe file that K (or the panel) adds the camera to");
  cmd->add_option("--screenshot", options->viewer.screenshot, "PNG of the window written after --frames frames");
  cmd->add_option("--frames", options->viewer.frames, "Render this many frames, then exit (0: until closed)")
      ->capture_default_str();
  cmd->add_flag("--hide-panel", options->hidePanel, "Start with the panel hidden (F1 toggles it)");
  cmd->callback([options] { runView(*options); });
}

}  // namespace sombra::cli

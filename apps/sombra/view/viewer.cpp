#include "viewer.hpp"

#include <optional>
#include <vector>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "camera_control.hpp"
#include "cube_faces_overlay.hpp"
#include "difference_overlay.hpp"
#include "frame_source.hpp"
#include "light_handle.hpp"
#include "octree_overlay.hpp"
#include "panel.hpp"
#include "presenter.hpp"
#include "projection.hpp"
#include "silhouette_overlay.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/scene/camera_path.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/timer.hpp"
#include "window.hpp"

namespace sombra::cli::view {
namespace {

constexpr size_t kGraphFrames = 120;

gpu::MethodOptions methodOptions(const ViewState& state) {
  const gpu::MethodTraits& traits = gpu::findMethod(state.method);
  gpu::MethodOptions options;
  options.method = traits.method;
  for (const auto& [option, value] : state.values)
    if (traits.takes(option)) gpu::setOptionValue(options, option, value);
  return options;
}

// The Dear ImGui context with its GLFW backend, for the presenter's Vulkan backend to draw.
class ImGuiContext {
 public:
  explicit ImGuiContext(GLFWwindow* window) {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window, true);
  }
  ~ImGuiContext() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
};

CameraInput cameraInput(float seconds) {
  const ImGuiIO& io = ImGui::GetIO();
  CameraInput input;
  input.seconds = seconds;
  if (!io.WantCaptureKeyboard) {
    auto axis = [](int plus, int minus) { return float(ImGui::IsKeyDown(plus)) - float(ImGui::IsKeyDown(minus)); };
    input.move = {axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q), axis(GLFW_KEY_W, GLFW_KEY_S)};
  }
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseDown(ImGuiMouseButton_Right))
      input.drag = {io.MouseDelta.x, io.MouseDelta.y};
    input.wheel = io.MouseWheel;
  }
  return input;
}

std::string cubeFacesText(const std::optional<uint32_t>& faces) {
  if (!faces) return "faces drawn: decided per object on the GPU (--cube-culling objects)";
  std::string names;
  for (uint32_t face = 0; face < 6; ++face)
    if (*faces & (1u << face)) names += fmt::format(" {}", cubeFaceName(face));
  return fmt::format("faces drawn:{}", names.empty() ? " none" : names);
}

Keyframe keyframeOf(const Camera& camera) { return {camera.position, camera.direction, camera.up}; }

}  // namespace

void runViewer(Scene scene, const ViewerOptions& o) {
  ViewState state = o.state;
  std::vector<Camera> path;
  if (!o.flythrough.empty()) path = catmullRomPath(loadKeyframes(o.flythrough), o.pathFrames, scene.camera.fovYDegrees);

  Window window(o.width, o.height, fmt::format("sombra view {}", scene.name));
  ImGuiContext imgui(window.handle());
  Presenter presenter(window.handle(), o.device);
  FrameSource frames(scene, presenter.externalDevice());
  PanelInfo info;
  info.device = fmt::format("render and present: {}", presenter.deviceName());
  for (const gpu::MethodTraits& traits : gpu::methodTraits())
    for (const gpu::DeviceFeature f : frames.missingFeatures(traits))
      info.missingFeatures[traits.name].emplace_back(gpu::featureName(f));
  const auto missing = info.missingFeatures.find(state.method);
  if (missing != info.missingFeatures.end())
    throw UnsupportedError(fmt::format("method {} needs {}", state.method, fmt::join(missing->second, ", ")));
  frames.open(methodOptions(state), presenter.width(), presenter.height());
  std::string runningMethod = state.method;

  CameraControl camera(scene.camera, scene.bounds());
  LightHandle lightHandle;
  StageHistory stages(kGraphFrames);
  std::optional<SilhouetteOverlay> silhouettes;
  std::optional<OctreeOverlay> octree;  // built on first use, again after the scene moved
  state.animated = o.animation.has_value();
  double shownTime = state.time;  // the time of the positions the scene holds
  std::vector<Keyframe> recorded;
  info.stages = &stages;
  info.recordPath = o.record;
  info.playing = !path.empty();
  uint32_t screenshots = 0;
  Timer clock;

  for (uint32_t frame = 0; !glfwWindowShouldClose(window.handle()); ++frame) {
    glfwPollEvents();
    const float seconds = float(clock.milliseconds() * 1e-3);
    clock.reset();
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();

    const uint32_t width = presenter.width(), height = presenter.height();
    if (path.empty()) {
      const ViewProjection projection(camera.camera(), std::max(width, 1u), std::max(height, 1u));
      if (!lightHandle.update(state.light, projection)) camera.update(cameraInput(seconds));
    } else {
      camera.set(path[frame % path.size()]);
    }
    PanelActions actions;
    if (state.showPanel) actions = drawPanel(state, camera, info);
    if (!io.WantCaptureKeyboard) {
      if (ImGui::IsKeyPressed(GLFW_KEY_F1)) state.showPanel = !state.showPanel;
      if (ImGui::IsKeyPressed(GLFW_KEY_C))
        camera.setMode(camera.mode() == CameraMode::Fly ? CameraMode::Orbit : CameraMode::Fly);
      if (ImGui::IsKeyPressed(GLFW_KEY_P)) state.playing = !state.playing;
      actions.addKeyframe |= ImGui::IsKeyPressed(GLFW_KEY_K) && !o.record.empty();
      actions.screenshot |= ImGui::IsKeyPressed(GLFW_KEY_F12);
    }
    if (actions.addKeyframe) {
      recorded.push_back(keyframeOf(camera.camera()));
      saveKeyframes(o.record, recorded);
      info.recordedKeyframes = recorded.size();
    }
    if (actions.methodChanged) {
      try {
        frames.open(methodOptions(state), width, height);
        runningMethod = state.method;
        info.error.clear();
        stages.clear();
      } catch (const std::exception& e) {
        info.error = e.what();
        state.method = runningMethod;
      }
    }
    ImGui::Render();
    if (width == 0 || height == 0) {
      glfwWaitEvents();  // minimized: nothing to render until the window is back
      presenter.present(Image(), nullptr, false);
      continue;
    }

    // Frame 0 shows the starting time; each later frame advances it while playing.
    if (state.animated && state.playing && frame > 0) state.time += o.frameTime > 0.0 ? o.frameTime : double(seconds);
    std::optional<double> updateMs;
    if (state.animated && state.time != shownTime) {
      const Timer update;
      scene.positions = o.animation->positionsAt(state.time);
      frames.updatePositions(scene.positions);
      silhouettes.reset();
      octree.reset();
      shownTime = state.time;
      updateMs = update.milliseconds();
    }

    frames.resize(width, height);
    const Camera& view = camera.camera();
    const bool last = o.frames > 0 && frame + 1 >= o.frames;
    const bool capture = actions.screenshot || (last && !o.screenshot.empty());
    ImDrawData* panel = state.showPanel ? ImGui::GetDrawData() : nullptr;
    std::optional<Image> shot;
    if (frames.onDevice() && !state.anyOverlay()) {
      info.framePath = "frames stay on the GPU: sombra's shaded image is blitted to the window";
      const DeviceFrame record = [&](VkCommandBuffer cmd) { return frames.record(cmd, {view, {state.light}}); };
      shot = presenter.present(record, panel, capture);
      std::map<std::string, double> stageMs{{gpu::stage::kTotal, presenter.frameGpuMs()}};
      if (updateMs) stageMs[gpu::stage::kUpdate] = *updateMs;
      stages.add(stageMs);
      info.memoryBytes = {{"pool blocks", frames.deviceStatistics().memoryBlockBytes}};
    } else {
      info.framePath = frames.onDevice() ? "overlays on: frames are read back, drawn over on the CPU and uploaded"
                                         : "rt-cpu: frames are made on the CPU and uploaded";
      Frame f = frames.render({view, {state.light}});
      stages.add(f.stageMs);
      info.memoryBytes = f.memoryBytes;
      Image image = std::move(f.shaded);
      const ViewProjection projection(view, width, height);
      if (state.overlay(Overlay::CubeFaces) && state.light.w != 0.0f) {
        drawCubeFaces(image, f.gbuffer, state.light);
        info.cubeFaces = cubeFacesText(drawnCubeFaces(scene, view, width, height, state.light, methodOptions(state)));
      }
      if (state.overlay(Overlay::Difference))
        info.differingPixels = drawReferenceDifference(image, frames.reference(), scene, view, state.light, f.gbuffer, f.mask);
      if (state.overlay(Overlay::Octree)) {
        if (!octree) octree.emplace(scene);
        const std::optional<uint64_t> voxel = octree->draw(image, projection, state.light);
        info.octreePath = voxel ? fmt::format("light in voxel {} (node index)", *voxel)
                                : "light outside the octree: hssv extracts by brute force";
      }
      if (state.overlay(Overlay::VolumeSides) || state.overlay(Overlay::Silhouette)) {
        if (!silhouettes) silhouettes.emplace(scene);
        if (state.overlay(Overlay::VolumeSides)) silhouettes->drawVolumeSides(image, projection, state.light);
        if (state.overlay(Overlay::Silhouette)) silhouettes->drawEdges(image, projection, state.light);
      }
      shot = presenter.present(image, panel, capture);
      frames.recycle(std::move(f), std::move(image));
    }
    if (capture && shot) writePng(last && !o.screenshot.empty() ? o.screenshot : fmt::format("sombra-view-{}.png", screenshots++), *shot);
    if (last && !o.screenshot.empty() && !shot)
      throw std::runtime_error("view: the last frame was not presented (window minimized?); no screenshot written");
    if (last) break;
  }
  const PresentCounts& counts = presenter.counts();
  fmt::print("view: {} frames: {} recorded on the device, {} read back to host memory, {} uploaded from it\n",
             counts.deviceFrames + counts.hostUploads, counts.deviceFrames, frames.readbacks(), counts.hostUploads);
  if (presenter.validationErrors() > 0)
    throw std::runtime_error(fmt::format("view: {} Vulkan validation errors, the first: {}", presenter.validationErrors(),
                                         presenter.firstValidationMessage()));
}

}  // namespace sombra::cli::view

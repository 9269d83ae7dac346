#include "panel.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>
#include <imgui.h>

namespace sombra::cli::view {
namespace {

// A collapsible section; the method and the stage times start open, the rest closed, so that
// the panel leaves most of a small window to the view.
bool section(const char* title, bool open = false) {
  return ImGui::CollapsingHeader(title, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}

bool methodPicker(ViewState& state, const PanelInfo& info) {
  bool changed = false;
  if (!ImGui::BeginCombo("method", state.method.c_str())) return false;
  for (const gpu::MethodTraits& traits : gpu::methodTraits()) {
    const auto missing = info.missingFeatures.find(traits.name);
    const bool runs = missing == info.missingFeatures.end() || missing->second.empty();
    const std::string label =
        runs ? traits.name : fmt::format("{} (needs {})", traits.name, fmt::join(missing->second, ", "));
    if (ImGui::Selectable(label.c_str(), traits.name == state.method, runs ? 0 : ImGuiSelectableFlags_Disabled) &&
        traits.name != state.method) {
      state.method = traits.name;
      changed = true;
    }
  }
  ImGui::EndCombo();
  return changed;
}

// One widget per option the method takes: a combo for choices, a text field (applied on Enter)
// for a number or vector.
bool methodOptions(ViewState& state) {
  bool changed = false;
  for (const gpu::MethodOption option : gpu::findMethod(state.method).options) {
    const gpu::OptionSchema& schema = gpu::optionSchema(option);
    const char* label = schema.flag.c_str() + 2;
    std::string& value = state.values[option];
    if (!schema.choices.empty()) {
      if (ImGui::BeginCombo(label, value.c_str())) {
        for (const std::string& choice : schema.choices)
          if (ImGui::Selectable(choice.c_str(), choice == value) && choice != value) {
            value = choice;
            changed = true;
          }
        ImGui::EndCombo();
      }
      continue;
    }
    char buffer[64] = {};
    std::strncpy(buffer, value.c_str(), sizeof(buffer) - 1);
    if (ImGui::InputText(label, buffer, sizeof(buffer), ImGuiInputTextFlags_EnterReturnsTrue)) {
      value = buffer;
      changed = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s; Enter applies)", schema.help.c_str(), schema.valueName.c_str());
  }
  return changed;
}

void stageGraphs(const StageHistory& stages) {
  for (const auto& [stage, values] : stages.series()) {
    if (values.empty()) continue;
    const float top = *std::max_element(values.begin(), values.end());
    const std::string overlay = fmt::format("{} {:.2f} ms", stage, values.back());
    ImGui::PlotLines(("##" + stage).c_str(), values.data(), int(values.size()), 0, overlay.c_str(), 0.0f,
                     std::max(top, 1e-3f) * 1.1f, ImVec2(220, 28));
  }
}

}  // namespace

PanelActions drawPanel(ViewState& state, CameraControl& camera, const PanelInfo& info) {
  PanelActions actions;
  ImGui::SetNextWindowPos(ImVec2(6, 6), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(250, std::min(ImGui::GetIO().DisplaySize.y - 12.0f, 420.0f)), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::Begin("sombra view (F1 hides)");
  ImGui::PushItemWidth(120);
  if (section("method", true)) {
    actions.methodChanged |= methodPicker(state, info);
    actions.methodChanged |= methodOptions(state);
    if (!info.error.empty()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", info.error.c_str());
  }
  if (section("light")) {
    ImGui::DragFloat3("xyz", &state.light.x, 0.05f);
    ImGui::Text("w = %g (%s)", state.light.w, state.light.w == 0.0f ? "directional" : "point; drag its handle");
  }
  if (state.animated && section("animation", true)) {
    ImGui::Checkbox("play (P)", &state.playing);
    double step = 0.05;
    ImGui::InputScalar("seconds", ImGuiDataType_Double, &state.time, &step, nullptr, "%.3f");
  }
  if (section(info.playing ? "camera (flythrough playing)" : "camera (C switches)")) {
    int mode = int(camera.mode());
    ImGui::RadioButton("fly: WASD, Q/E, drag", &mode, int(CameraMode::Fly));
    ImGui::RadioButton("orbit: drag, wheel", &mode, int(CameraMode::Orbit));
    camera.setMode(CameraMode(mode));
    const Camera& c = camera.camera();
    ImGui::Text("at %.3g, %.3g, %.3g", c.position.x, c.position.y, c.position.z);
    ImGui::Text("looking %.3g, %.3g, %.3g", c.direction.x, c.direction.y, c.direction.z);
    if (!info.recordPath.empty()) {
      actions.addKeyframe = ImGui::Button("add keyframe (K)");
      ImGui::SameLine();
      ImGui::Text("%zu in %s", info.recordedKeyframes, info.recordPath.c_str());
    }
    actions.screenshot = ImGui::Button("screenshot (F12)");
  }
  if (section("overlays", true)) {
    for (size_t o = 0; o < size_t(Overlay::Count); ++o) {
      const char* method = overlayMethod(Overlay(o));
      const bool applies = !*method || state.method == method;
      const std::string label = applies ? overlayName(Overlay(o)) : fmt::format("{} ({} only)", overlayName(Overlay(o)), method);
      ImGui::BeginDisabled(!applies);
      ImGui::Checkbox(label.c_str(), &state.overlays[o]);
      ImGui::EndDisabled();
    }
    if (state.overlay(Overlay::Difference))
      ImGui::Text("%llu pixels differ from the reference", static_cast<unsigned long long>(info.differingPixels));
    if (state.overlay(Overlay::Octree)) ImGui::TextUnformatted(info.octreePath.c_str());
    if (state.overlay(Overlay::CubeFaces)) ImGui::TextUnformatted(info.cubeFaces.c_str());
    ImGui::TextWrapped("%s", info.framePath.c_str());
  }
  if (section("stage times", true) && info.stages) stageGraphs(*info.stages);
  if (section("device and memory")) {
    ImGui::TextWrapped("%s", info.device.c_str());
    for (const auto& [owner, bytes] : info.memoryBytes) ImGui::Text("%-12s %10.2f MB", owner.c_str(), double(bytes) / 1e6);
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return actions;
}

}  // namespace sombra::cli::view

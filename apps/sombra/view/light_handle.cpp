#include "light_handle.hpp"

#include <optional>

#include <imgui.h>

namespace sombra::cli::view {
namespace {

constexpr float kRadius = 7.0f;  // pixels; the handle is grabbed within twice that

}  // namespace

bool LightHandle::update(glm::vec4& light, const ViewProjection& projection) {
  if (light.w <= 0.0f) return false;
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec3 position = glm::vec3(light) / light.w;
  const std::optional<glm::vec2> at = projection.project(position);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging_ = false;
  if (at && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse &&
      glm::length(glm::vec2(io.MousePos.x, io.MousePos.y) - *at) <= 2.0f * kRadius)
    dragging_ = true;
  if (dragging_)
    light = glm::vec4(projection.moveInImagePlane(position, {io.MouseDelta.x, io.MouseDelta.y}) * light.w, light.w);
  if (at) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    draw->AddCircleFilled(ImVec2(at->x, at->y), kRadius, IM_COL32(255, 230, 80, 255));
    draw->AddCircle(ImVec2(at->x, at->y), kRadius + 2.0f, IM_COL32(0, 0, 0, 255), 0, 2.0f);
  }
  return dragging_;
}

}  // namespace sombra::cli::view

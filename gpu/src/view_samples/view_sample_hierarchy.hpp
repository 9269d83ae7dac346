#pragma once
// The family "view-sample hierarchies" (Sintorn et al.'s PTSV, Ch. 3.2.2): a screen-space
// hierarchy over the G-buffer's view samples, built each frame on the GPU, whose cells bound their
// samples by a world-space box. Methods test shadow frusta against the boxes top-down.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "context.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "view_samples/view_sample_hierarchy_layout.h"

namespace sombra::gpu {

// The level table and boxes as the shaders read them (view_sample_hierarchy_layout.h). Level k >= 1
// groups tile.x x tile.y cells of level k - 1 (tile.x * tile.y = B at every level, the shape chosen
// per level to keep the grid square), up to a single cell.
using glsl::HierarchyBox;
using glsl::HierarchyLevel;
using glsl::kBoxesPerCell;

// The branching factors a hierarchy takes.
inline constexpr uint32_t kBranchingFactors[] = {8, 16, 32, 64};

// The levels of a width x height grid under branching factor `branching` (one of
// kBranchingFactors; width, height > 0): at least two, the last a single cell.
std::vector<HierarchyLevel> hierarchyLevels(uint32_t width, uint32_t height, uint32_t branching);

// Boxes (HierarchyBox) of every level >= 1; words of one bit per cell of every level.
uint32_t hierarchyBoxCount(const std::vector<HierarchyLevel>& levels);
uint32_t hierarchyMarkWords(const std::vector<HierarchyLevel>& levels);
// The texels, rows and bytes of the box image (view_sample_hierarchy.glslh) for `boxes` boxes.
uint64_t hierarchyBoxTexels(uint64_t boxes);
uint64_t hierarchyBoxImageRows(uint64_t boxes);
uint64_t hierarchyBoxImageBytes(uint64_t boxes);

class ViewSampleHierarchy {
 public:
  // For the G-buffer of `gbuffer` (which must outlive it), branching factor `branching`; `scale`:
  // the scene's largest absolute local coordinate, which the samples' boxes need (sample_bounds.glslh).
  // The box image's rows must be within maxImageDimension2D (Context::createImage() throws).
  ViewSampleHierarchy(const Context& context, const GBufferPass& gbuffer, uint32_t branching, float scale);

  // Records the build, level by level. Orders itself after the G-buffer pass (whose colour
  // images it reads as GBufferPass::record() leaves them) and after earlier compute reads of the
  // boxes; on exit the boxes are visible to compute shaders, the box image in the general layout.
  void record(vk::CommandBuffer cmd) const;
  // The scene's moved scale for the builds recorded from now on (Session::updatePositions).
  void setScale(float scale) { scale_ = scale; }

  const std::vector<HierarchyLevel>& levels() const { return levels_; }
  uint32_t topLevel() const { return uint32_t(levels_.size()) - 1; }
  uint32_t markWords() const { return hierarchyMarkWords(levels_); }
  const Buffer& levelBuffer() const { return levelBuffer_; }
  vk::ImageView boxes() const { return *boxes_.view; }
  uint64_t memoryBytes() const { return levelBuffer_.size + boxes_.bytes; }

 private:
  const Context& context_;
  float scale_;
  std::vector<HierarchyLevel> levels_;
  Buffer levelBuffer_;
  Image boxes_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu

#pragma once
// The light-space grid the precise light-space methods share (dpm; Story's deep primitive map,
// thesis Sec. 3.2.2): per texel of the light's faces, a list of the triangles that may shadow the
// samples whose direction from the light falls in the texel.
//
// A point light has the six cube faces (face f looks along + (even f) or - (odd f) axis f / 2),
// a directional light one orthographic face over the scene's bounding sphere. Coverage is
// conservative: every triangle whose cone from the light comes within margin() texel coordinates
// (texel coordinates span [-1, 1] per face) of a texel, by exact arithmetic, is in the texel's
// list, or, where it spans many texels of the face, in the face's list (light_grid.glslh,
// light_grid_coverage.glslh, light_grid_bin.comp.glsl). Triangles whose plane holds the light
// exactly (light_sides.hpp), which shadow nothing, are in no list, nor are those the light's
// closed-part rules drop (closed_part_rules.hpp), where they are on. A list whose nodes did not fit
// is marked overflowed; lookups must then decide its samples without it. The grid is rebuilt per
// light.
#include <cstdint>

#include <glm/glm.hpp>

#include "closed_part_rules.hpp"
#include "compute_stage.hpp"
#include "glsl/light_grid_frame.h"
#include "light_constants.hpp"
#include "light_sides.hpp"
#include "scene_resources.hpp"
#include "sombra/gpu/method_options.hpp"

namespace sombra::gpu {

// The push constants of every light-grid shader, 128 bytes (the push constants every device takes).
using glsl::LightGridFrame;

// Throws OptionError(option, ...) unless `size` is a power of two in [16, 4096]; returns it.
uint32_t checkedLightGridSize(uint32_t size, MethodOption option);

// The constants of a grid of `size` texels per face for `light` (lightConstants() of the frame's
// light) writing mask layer `maskLayer`, capacity 0, every face to cover. Lists hold the triangles within a quarter
// texel (margin), so a sample whose texel coordinates are known to within an eighth finds every
// triangle that can shadow it in its texel's list. A point light farther than 2^40 scene scales
// from the frame's origin gets the orthographic face along its direction from the scene, its rays'
// spread over the scene added to errorW (the cube faces' coordinates would overflow).
LightGridFrame lightGridFrame(const SceneResources& scene, const LightConstants& light, uint32_t size,
                              uint32_t maskLayer);

// dpm's lists: per texel, the triangles that cover it (light_grid_lists.glslh), and the lookups'
// copy of the triangles' corners and sides (triangle_image.glslh), side 0 for a triangle its
// closed part drops (it then shadows nothing the definition needs).
class LightGrid {
 public:
  // A grid of `size` x `size` texels per face (a power of two in [16, 4096]) with room for `nodes`
  // (triangle, texel) pairs (0: nodesFor(triangles, size)), leaving out the triangles the closed
  // parts drop where `closedParts` (ClosedPartRules); throws OptionError(option, ...) for a size out
  // of range, OptionError(MemoryBudget, ...) for a triangle image over the device's
  // maxImageDimension2D, and the limit errors of Context::createBuffer().
  LightGrid(const Context& context, SceneResources& scene, uint32_t size, uint64_t nodes, MethodOption option,
            bool closedParts);

  // Pairs a grid of `size` allocates for a scene of `triangles` unless told otherwise: eight per
  // triangle, and one per texel of every face for the few large triangles near the light.
  static uint64_t nodesFor(uint64_t triangles, uint32_t size);
  static uint64_t bytesFor(uint64_t triangles, uint32_t size, uint64_t nodes);

  // The constants for `light` (lightConstants()) writing mask layer `maskLayer`.
  LightGridFrame frame(const LightConstants& light, uint32_t maskLayer) const;

  // Computes the light's sides and closed-part rules (those for `worldLight`, the world light of
  // `frame`'s), writes the triangle image, clears the lists and bins every triangle for `frame`;
  // ends with the sides, the image and the lists visible to compute shaders. Orders itself after
  // earlier compute reads of the grid.
  void record(vk::CommandBuffer cmd, const LightGridFrame& frame, const glm::vec4& worldLight);
  // The scene's positions moved: from the next record() on no closed part drops a triangle
  // (ClosedPartRules::positionsMoved()).
  void positionsMoved() { closedParts_.positionsMoved(); }

  // Bindings 0-6 of light_grid.glslh and light_grid_lists.glslh, in order.
  std::array<const Buffer*, 7> buffers() const;
  // The triangle image (triangle_image.hpp) for this light, in the general layout after record().
  vk::ImageView triangleImage() const { return *triangles_.view; }
  uint64_t memoryBytes() const;

 private:
  const Context& context_;
  const SceneResources& scene_;
  uint32_t size_;
  uint32_t capacity_;
  LightSides sides_;
  ClosedPartRules closedParts_;
  Buffer heads_;
  Buffer nodes_;
  Buffer control_;
  Buffer overflowed_;
  Image triangles_;
  ComputeStage bin_;
  ComputeBindings triangleBindings_;
  SharedPipeline trianglePipeline_{nullptr};
};

}  // namespace sombra::gpu

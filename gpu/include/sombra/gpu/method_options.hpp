#pragma once
// What a caller chooses for a method: typed options in one struct per family, held in
// MethodOptions, and their reflection (methodOptionSchemas(), optionValue(), setOptionValue()):
// one table row per option gives its flag, its member, the spelling of its values, its help, and
// takes its default from the struct's own initializer. The CLI, the viewer's panel, the bench
// suites and the Python module set options through that table by their CLI spelling.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/silhouette/silhouette.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {

// Every shadow method, in the order `sombra methods` lists them: rt-cpu, then the Vulkan methods.
// Its name, traits and constructor are its row of one table, the registry behind methodTraits()
// (methods.hpp), which holds the rows in the order of this enum.
enum class Method : uint32_t {
  RtCpu,
  Rt,
  Cssv,
  Cpusv,
  Hssv,
  Gssv,
  Vssv,
  Tssv,
  TssvTriangleTwoPass,
  TssvTriangleSinglePass,
  Sm,
  Cube,
  Dpsm,
  Ptsv,
  Cptsv,
  Mtsv,
  Dpsv,
  Dpm,
  Ofts,
};
// How many there are: the last enumerator + 1.
inline constexpr uint32_t kMethodCount = uint32_t(Method::Ofts) + 1;

// The method's name, MethodTraits::name: "rt-cpu", "rt", "tssv-triangle-two-pass", ...
const std::string& methodName(Method method);
// Throws InputError(input::kMethod, ...) listing the known methods when `name` is none of them.
Method parseMethod(const std::string& name);

// Options a method may take (MethodTraits::options). Each has one CLI flag taking a value.
enum class MethodOption : uint32_t {
  Counting,
  RtRebuild,
  Algorithm,
  Kernel,
  VolumeCounter,
  // Shadow maps (Ch. 4)
  SmSize,
  SmDepthFormat,
  DepthBias,
  SlopeBias,
  NormalOffset,
  SpotDirection,
  SpotFov,
  CubeCulling,
  ParaboloidCulling,
  PtsvBranching,
  CptsvMemoryReduction,
  CptsvHierarchy,
  MemoryBudget,
  DpsvTraversal,
  DpsvCoherent,
  DpsvClosedParts,
  DpmSize,
  OftsSize,
  HssvIds,
  HssvHierarchy,
  GBufferPlanes,
  ShadingGroup,
  Extrusion,
  Scissor,
  OftsDepthBound,
  OftsCoverage,
  OftsHeatSize,
  OftsReprojectionThreshold,
  OftsReprojectionRectangles,
  OftsClosedParts,
  DpmClosedParts,
  PtsvClosedParts,
};

// The stencil shadow-volume methods (cssv, cpusv, hssv, gssv, vssv, tssv, tssv-triangle-*).
struct StencilOptions {
  // --counting: ZPass counts the volume faces in front of each sample (Alg. 1) from the camera's
  // own count, ZFail those behind it with caps (Alg. 3); Auto takes z-pass for a light of a frame
  // wherever it is exact (the camera inside volumes too, with its count), i.e. unless a side of
  // that light's volume may come nearer the camera than the near plane's corners, and z-fail
  // there. Forced ZPass in such a frame is an OptionError(Counting).
  enum class Counting { Auto, ZPass, ZFail };
  // --volume-counter: Stencil counts in the 8-bit stencil, which reads 256 k overlapping volumes
  // as none; Float in a float colour attachment, exact up to 2^24; Auto takes the stencil for a
  // light unless volumeOverlapBound() says more than 255 volumes may overlap.
  enum class VolumeCounter { Auto, Stencil, Float };
  // --extrusion (the methods with separate sides: cssv, cpusv, hssv, gssv, vssv, tssv): Finite
  // clips the sides under z-pass to the faces of the scene's box that have the camera on their
  // inner side, where every segment from the camera to a receiver runs; Infinite rasterizes them
  // to infinity. Z-fail keeps infinite, closed volumes either way.
  enum class Extrusion { Finite, Infinite };
  // --scissor: Box draws the volumes within a scissor rectangle around the scene's box as the
  // camera projects it (thesis Sec. 3.1.6), outside which no pixel holds a receiver; Off within
  // the whole image.
  enum class Scissor { Box, Off };

  Counting counting = Counting::Auto;
  VolumeCounter volumeCounter = VolumeCounter::Auto;
  Extrusion extrusion = Extrusion::Finite;
  Scissor scissor = Scissor::Box;
};

// The shadow maps (sm, cube, dpsm); what each flag means is in methodOptionSchemas().
struct ShadowMapOptions {
  enum class DepthFormat { D32, D16 };
  // cube (--cube-culling none | objects | efc) and dpsm (--paraboloid-culling none | objects |
  // pc): every layer of every mesh, meshes culled per layer by bounding spheres (Optim), and
  // layers outside the view frustum culled too (EFC, PC).
  enum class Culling { None, Objects, Frustum };

  uint32_t size = 1024;  // --sm-size: a power of two in [256, 8192] within the device's limits
  DepthFormat depthFormat = DepthFormat::D32;  // --sm-depth-format
  float depthBias = 1.0f;                      // --depth-bias
  float slopeBias = 2.0f;                      // --slope-bias
  float normalOffset = 1.0f;                   // --normal-offset, texel footprints
  std::optional<glm::vec3> spotDirection;      // sm (--spot-direction): non-zero; none: towards the scene's centre
  float spotFovDegrees = 90.0f;                // sm (--spot-fov): in (0, 170]
  Culling cubeCulling = Culling::Frustum;
  Culling paraboloidCulling = Culling::Frustum;
};

// The view-sample hierarchies (ptsv, cptsv).
struct ViewSampleOptions {
  // --cptsv-memory-reduction: the depth clusters in one shared pool (On) or B slots per cell
  // (Off); Auto: pooled where the slots would take more than 256 MiB or exceed the budget or the
  // device.
  enum class MemoryReduction { Auto, On, Off };
  // --cptsv-hierarchy: the tile hierarchy with depth clusters under its lowest cells, or the
  // thesis' hierarchy over the clusters sorted by Morton key of tile and depth slice.
  enum class Hierarchy { Tiles, Morton };

  uint32_t branching = 32;  // --ptsv-branching: 8, 16, 32 or 64 children per hierarchy cell
  MemoryReduction memoryReduction = MemoryReduction::Auto;
  Hierarchy hierarchy = Hierarchy::Tiles;
  // --ptsv-closed-parts: no frustum and no traversal for the triangles of the closed parts the
  // light provably does not need (sombra/topology/closed_parts.hpp); the mask is the same either way.
  bool closedParts = true;
};

// dpsv's traversal of the TOP tree.
struct DpsvOptions {
  // --dpsv-traversal: a long stack, a short one that goes on stacklessly when full, or none.
  enum class Traversal { Stack, Hybrid, Stackless };

  Traversal traversal = Traversal::Stack;
  bool coherent = false;  // --dpsv-coherent: the samples of a subgroup traverse the tree's top together
  // --dpsv-closed-parts: leave out of the tree the triangles of the closed parts the light
  // provably does not need (sombra/topology/closed_parts.hpp); the mask is the same either way.
  bool closedParts = true;
};

// The light-space grids (dpm, ofts).
struct LightGridOptions {
  // --ofts-coverage: how each triangle finds its texels: Compute walks its conservative coverage
  // in a compute shader, Raster rasterizes it into the faces' grids; Auto is compute.
  enum class Coverage { Auto, Compute, Raster };

  uint32_t dpmSize = 512;    // --dpm-size: texels per side of each light-space face
  // --dpm-closed-parts: the triangles of the closed parts the light provably does not need
  // (sombra/topology/closed_parts.hpp) are in no list and tested as lit; the mask is the same.
  bool dpmClosedParts = true;
  uint32_t oftsSize = 512;   // --ofts-size: texels per side of each face of the IZB heads
  bool oftsDepthBound = true;  // --ofts-depth-bound: skip texels nearer the light than the triangle
  Coverage oftsCoverage = Coverage::Auto;
  uint32_t oftsHeatSize = 512;             // --ofts-heat-size: texels per side of each face of the heat map
  uint32_t oftsReprojectionThreshold = 0;  // --ofts-reprojection-threshold: samples per heat texel; 0: off
  uint32_t oftsReprojectionRectangles = 1;  // --ofts-reprojection-rectangles: reprojected rectangles per face, a square
  // --ofts-closed-parts: no traversal for the triangles of the closed parts the light provably
  // does not need (sombra/topology/closed_parts.hpp); the mask is the same either way.
  bool oftsClosedParts = true;
};

struct HssvOptions {
  // --hssv-ids: the octree's edge IDs on the GPU in blocks of bit-packed offsets, or expanded
  // to 32 bits (hssv_octree_buffers.hpp).
  enum class Ids { Compressed, Expanded };
  // --hssv-hierarchy: what bounds the edges a light's silhouette tests: the thesis' octree
  // (Ch. 7; the thesis' tables), the edge clusters bounded by the box of their planes
  // (hssv_edge_clusters.hpp), or per light (Auto, the default: the clusters for directional
  // lights and point lights outside the octree's box, the octree for point lights inside it, each
  // where it measured faster on lavapipe, docs/PERFORMANCE.md). The mask is the same for each.
  enum class Hierarchy { Octree, Clusters, Auto };

  Ids ids = Ids::Compressed;
  Hierarchy hierarchy = Hierarchy::Auto;
};

// What every Vulkan method shares: the G-buffer and shading passes, whose output is the same for
// every choice.
struct FrameOptions {
  // --gbuffer-planes: each triangle's plane computed in the vertex stage of a non-indexed draw
  // (Vertex), in every fragment (Fragment), or once per pixel by a compute pass after a
  // visibility pass that rasterizes depth and triangle index alone (Visibility).
  enum class GBufferPlanes { Vertex, Fragment, Visibility };
  // --shading-group: how the shading pass groups its pixels: a compute pass of work groups of one
  // row segment of 64 pixels (Row64) or of 8x8 tiles, or a fragment pass, one triangle over the
  // image with the shaded image its colour attachment (Fragment: the rasterizer's tiles).
  enum class ShadingGroup { Row64, Tile8x8, Fragment };

  GBufferPlanes gbufferPlanes = GBufferPlanes::Vertex;
  ShadingGroup shadingGroup = ShadingGroup::Row64;
};

struct RtOptions {
  // --rt-rebuild: the acceleration structures built once, or again at the start of every frame.
  enum class Rebuild { Once, EveryFrame };

  Rebuild rebuild = Rebuild::Once;
};

// cpusv's CPU silhouette extraction (sombra/silhouette/silhouette.hpp).
struct CpusvOptions {
  MultiplicityAlgorithm algorithm = MultiplicityAlgorithm::ReferenceEdge;  // --algorithm
  SilhouetteKernel kernel = SilhouetteKernel::Threads;                     // --kernel
};

// Not options: capacities that sombra's own tests shrink to reach the fallback paths of a full
// buffer, which must leave the mask the same. No flag, no schema; 0 (or all bits) is the
// method's own sizing.
struct TestHooks {
  // The layers (bit i: cube face i, paraboloid i) a shadow map may draw into; the others stay
  // empty (lit): tests drop a layer that culling keeps to show it was needed.
  uint32_t shadowMapLayers = ~0u;
  // ptsv: (triangle, cell) pairs per traversal queue; a smaller queue only moves work to the
  // depth-first path of a full queue.
  uint32_t ptsvQueuePairs = 0;
  // cptsv with the memory reduction: clusters the pool holds; a small pool only sends cells to
  // the sample-by-sample path.
  uint32_t cptsvPoolClusters = 0;
  // dpm: (triangle, texel) pairs the light-space grid holds; a texel whose list does not fit has
  // its samples test every triangle.
  uint64_t lightGridNodes = 0;
  // ofts: the pool's nodes, the lists' links beyond each sample's first; a sample whose nodes do
  // not fit tests every triangle.
  uint64_t oftsPoolNodes = 0;
};

// How the GPU times a frame (MethodOptions::timing). Timing never changes the masks or the image:
// no pass relies on the timer for its ordering.
enum class Timing {
  Off,     // no timestamps: stageMs holds the CPU stages alone
  Stages,  // a timestamp and an execution barrier after every stage: each stage, "total" and "shadow"
  Frame,   // two timestamps, at the frame's start and end, nothing between the stages: "total_frame"
  Both,    // every frame rendered twice, timed Stages and Frame (which first alternates): all of the above
};

// "off" | "stages" | "frame" | "both"; throws InputError(input::kTiming, ...) for another spelling.
Timing parseTiming(const std::string& spelling);
const char* toString(Timing timing);

// A value other than the default of an option the method does not take (MethodTraits::options)
// is an OptionError.
struct MethodOptions {
  Method method = Method::Rt;  // the renderer runs the Vulkan methods, not rt-cpu
  StencilOptions stencil;
  ShadowMapOptions shadowMap;
  ViewSampleOptions viewSamples;
  DpsvOptions dpsv;
  LightGridOptions lightGrid;
  HssvOptions hssv;
  RtOptions rt;
  CpusvOptions cpusv;
  FrameOptions frame;
  uint64_t memoryBudgetMiB = 0;  // ptsv, cptsv, dpsv (--memory-budget): 0 is no budget
  TestHooks testHooks;

  uint32_t warmupFrames = 2;    // rendered first, their times discarded
  uint32_t measuredFrames = 3;  // > 0; stage times are means over these
  Timing timing = Timing::Stages;
  // The per-sample methods count their own work on the GPU (bench --work-counters): each adds its
  // counts (their keys in its header) to PathTimes::frameCounts. A counting build of the shaders
  // (a specialisation constant), so the masks are the same and the path without counting pays
  // nothing; the stage times with counting are not the method's.
  bool workCounters = false;
};

struct OptionSchema {
  MethodOption option;
  std::string name;                  // "counting": the suite files' and the Python module's key
  std::string flag;                  // "--counting": "--" + name
  std::vector<std::string> choices;  // empty: a free value
  std::string defaultValue;          // the value of MethodOptions{}: one of choices, or "" for none
  std::string help;
  // Options with a free value (a number, a vector): what it is, e.g. "N" or "X,Y,Z"; "" for
  // options with choices.
  std::string valueName;
};

// Every option, in the order of the enum.
const std::vector<OptionSchema>& methodOptionSchemas();
const OptionSchema& optionSchema(MethodOption option);
// The schema named `name` ("counting", without the flag's dashes), or null.
const OptionSchema* findOptionSchema(const std::string& name);

// The value of `option` in `options` as the CLI spells it ("" for a spot direction left to its
// default). Throws OptionError for an enum member that holds none of its values.
std::string optionValue(const MethodOptions& options, MethodOption option);
// Sets `option` from that spelling. Throws OptionError for a value that is not a choice of the
// option, not a number where it takes one, or a spot direction that is not three finite numbers
// with a non-zero length. Ranges that depend on the device are the method's to check.
void setOptionValue(MethodOptions& options, MethodOption option, const std::string& value);

// A method option that cannot be used as given: carries the option, so that a front end names it
// its own way (the CLI by its flag). what() is "option <name>: <problem>", source() "option <name>".
class OptionError : public InputError {
 public:
  OptionError(MethodOption option, const std::string& problem);
  MethodOption option() const { return option_; }
  const std::string& problem() const { return problem_; }

 private:
  MethodOption option_;
  std::string problem_;
};

}  // namespace sombra::gpu

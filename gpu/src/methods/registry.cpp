#include "methods/registry.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "methods/cpusv/cpusv_method.hpp"
#include "methods/cssv/cssv_method.hpp"
#include "methods/cube/cube_method.hpp"
#include "methods/dpm/dpm_method.hpp"
#include "methods/dpsm/dpsm_method.hpp"
#include "methods/dpsv/dpsv_method.hpp"
#include "methods/gssv/gssv_method.hpp"
#include "methods/hssv/hssv_method.hpp"
#include "methods/mtsv/mtsv_method.hpp"
#include "methods/ofts/ofts_method.hpp"
#include "methods/ptsv/ptsv_method.hpp"
#include "methods/rt/rt_method.hpp"
#include "methods/sm/sm_method.hpp"
#include "methods/tssv/tssv_method.hpp"
#include "methods/tssv_triangle/tssv_triangle_method.hpp"
#include "methods/vssv/vssv_method.hpp"
#include "sombra/gpu/input_names.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

using F = DeviceFeature;
using O = MethodOption;

// Memory estimates (bytes of the method's own buffers) from the layouts in adjacency_buffers.hpp
// and the methods: a manifold mesh of T triangles has about 1.5 T edge instances of two opposite
// vertices and T / 2 welded vertices, so the reference-edge adjacency is about 88 bytes per
// triangle.
constexpr uint64_t kAdjacencyPerTriangle = 88;

uint64_t noMemory(const WorkloadSize&) { return 0; }
uint64_t rtMemory(const WorkloadSize& s) { return 160 * s.triangles; }
// Encoded copies (one uint per opposite vertex).
uint64_t cssvMemory(const WorkloadSize& s) { return (kAdjacencyPerTriangle + 12) * s.triangles; }
// Plus the depth-4 octree with its IDs as nibble varints (the default --hssv-ids compressed):
// 3.5 times cssv's on Sponza (23.3 MB for 66 k triangles); expanded IDs take about 2.7 times that.
uint64_t hssvMemory(const WorkloadSize& s) { return 7 * (kAdjacencyPerTriangle + 12) * s.triangles / 2; }
uint64_t gssvMemory(const WorkloadSize& s) { return kAdjacencyPerTriangle * s.triangles; }
// Plus one uvec4 side slot per opposite vertex (about three per triangle).
uint64_t vssvMemory(const WorkloadSize& s) { return (kAdjacencyPerTriangle + 48) * s.triangles; }
// Plus one uvec4 patch per edge instance.
uint64_t tssvMemory(const WorkloadSize& s) { return (kAdjacencyPerTriangle + 24) * s.triangles; }
// Caps of every triangle (z-fail) in each frame in flight's upload: 2 x 48 bytes per triangle.
uint64_t cpusvMemory(const WorkloadSize& s) { return (kAdjacencyPerTriangle + kFramesInFlight * 96) * s.triangles; }

// One D32 layer of the default 1024 x 1024 texels per spot map, six per cube, two per paraboloid pair.
constexpr uint64_t kDefaultLayerBytes = 4ull * 1024 * 1024;
uint64_t smMemory(const WorkloadSize&) { return kDefaultLayerBytes; }
uint64_t cubeMemory(const WorkloadSize&) { return 6 * kDefaultLayerBytes; }
uint64_t dpsmMemory(const WorkloadSize&) { return 2 * kDefaultLayerBytes; }

// Every Vulkan method reads the G-buffer, whose fragment stage needs gl_PrimitiveID.
MethodTraits deviceTraits(Method method, const char* name, MethodFamily family, std::vector<DeviceFeature> features,
                          std::vector<MethodOption> options, uint64_t (*memory)(const WorkloadSize&)) {
  std::vector<DeviceFeature> all = {F::GeometryShader};
  for (const DeviceFeature f : features)
    if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
  options.insert(options.end(), {O::GBufferPlanes, O::ShadingGroup});
  return {method, name, family, true, true, std::move(all), std::move(options), memory, {}};
}

// Shadow maps render layers from a geometry shader and are scored, not exact.
MethodTraits shadowMapTraits(Method method, const char* name, std::vector<MethodOption> options, uint64_t (*memory)(const WorkloadSize&)) {
  std::vector<MethodOption> all = {O::SmSize, O::SmDepthFormat, O::DepthBias, O::SlopeBias, O::NormalOffset};
  all.insert(all.end(), options.begin(), options.end());
  MethodTraits traits = deviceTraits(method, name, MethodFamily::ShadowMap, {F::GeometryShader}, std::move(all), memory);
  traits.precise = false;
  return traits;
}

MethodTraits stencilTraits(Method method, const char* name, std::vector<DeviceFeature> features, uint64_t (*memory)(const WorkloadSize&),
                           std::vector<MethodOption> extraOptions = {}) {
  features.insert(features.begin(), F::DepthClamp);
  std::vector<MethodOption> options = {O::Counting, O::VolumeCounter, O::Scissor};
  options.insert(options.end(), extraOptions.begin(), extraOptions.end());
  return deviceTraits(method, name, MethodFamily::ShadowVolume, std::move(features), std::move(options), memory);
}

// Stencil methods that draw the sides apart from the caps, in shaders that clip them to the scene
// (--extrusion finite, stencil/side_clip.glslh).
MethodTraits sidesTraits(Method method, const char* name, std::vector<DeviceFeature> features, uint64_t (*memory)(const WorkloadSize&),
                         std::vector<MethodOption> extraOptions = {}) {
  features.insert(features.begin(), F::ShaderClipDistance);
  extraOptions.push_back(O::Extrusion);
  return stencilTraits(method, name, std::move(features), memory, std::move(extraOptions));
}

constexpr const char* kAdjacencyUpdate =
    "adjacency rebuilt on the CPU (its welded order and planes follow the positions) and uploaded again";
constexpr const char* kAdjacencyInPlace =
    "adjacency rebuilt on the CPU (its welded order and planes follow the positions) and written into its "
    "buffers in place";
constexpr const char* kKeeps =
    "the method keeps its pipelines and sets (set up again only where the welding changes the edge or "
    "opposite counts)";
constexpr const char* kMadeAgain = "the method is set up again on the moved scene, pipelines from the cache";

// MethodTraits::positionUpdate of each method.
std::string positionUpdate(const std::string& method) {
  if (method == "rt-cpu") return "Embree's BVH built again on the CPU for the moved scene";
  if (method == "rt")
    return "the BLAS refitted in place on the GPU to the moved positions (mode UPDATE, built again every 8th "
           "move), the TLAS of its one instance built again";
  if (method == "hssv")
    return fmt::format("{}; the octree dropped: every light takes brute force from then on (no stage "
                       "edge_ranges), as building it again costs more than it saves; {}",
                       kAdjacencyInPlace, kKeeps);
  if (method == "vssv") return fmt::format("{}, and its side slots; {}", kAdjacencyInPlace, kKeeps);
  if (method == "tssv") return fmt::format("{}, and its edge patches; {}", kAdjacencyInPlace, kKeeps);
  for (const char* stencil : {"cssv", "gssv", "tssv-triangle-two-pass", "tssv-triangle-single-pass"})
    if (method == stencil) return fmt::format("{}; {}", kAdjacencyInPlace, kKeeps);
  if (method == "sm" || method == "cube" || method == "dpsm")
    return fmt::format("{} (its culling and layer bounds follow the scene's); the maps re-render every frame",
                       kMadeAgain);
  if (method == "dpsv" || method == "dpm")
    return "nothing rebuilt: its per-frame structures are built from the uploaded positions in every frame "
           "(dpsv takes the moved coordinate scale)";
  if (method == "ptsv" || method == "cptsv")
    return "nothing rebuilt: its frusta and hierarchy are built from the uploaded positions in every frame "
           "(it takes the moved coordinate scale)";
  if (method == "ofts")
    return "nothing rebuilt: its lists and grids are built from the uploaded positions in every frame (its "
           "cube faces' culling spheres recomputed on the CPU)";
  if (method == "mtsv")
    return fmt::format("{}: its ball tree of the triangles rebuilt on the CPU", kMadeAgain);
  return fmt::format("{}; {}", kAdjacencyUpdate, kMadeAgain);
}

std::vector<MethodEntry> withPositionUpdates(std::vector<MethodEntry> entries) {
  for (MethodEntry& entry : entries) entry.traits.positionUpdate = positionUpdate(entry.traits.name);
  return entries;
}

}  // namespace

const std::vector<MethodEntry>& methodRegistry() {
  static const std::vector<MethodEntry> entries = withPositionUpdates({
      {{Method::RtCpu, "rt-cpu", MethodFamily::Reference, true, false, {}, {}, noMemory, {}}, nullptr},
      {deviceTraits(Method::Rt, "rt", MethodFamily::RayTraced, {F::RayQuery, F::AccelerationStructure, F::BufferDeviceAddress},
                    {O::RtRebuild}, rtMemory),
       createRtMethod},
      {sidesTraits(Method::Cssv, "cssv", {}, cssvMemory), createCssvMethod},
      {sidesTraits(Method::Cpusv, "cpusv", {}, cpusvMemory, {O::Algorithm, O::Kernel}), createCpusvMethod},
      {sidesTraits(Method::Hssv, "hssv", {F::SubgroupBallot, F::SubgroupArithmetic}, hssvMemory, {O::HssvIds, O::HssvHierarchy}), createHssvMethod},
      {sidesTraits(Method::Gssv, "gssv", {F::GeometryShader}, gssvMemory), createGssvMethod},
      {sidesTraits(Method::Vssv, "vssv", {F::GeometryShader}, vssvMemory), createVssvMethod},
      {sidesTraits(Method::Tssv, "tssv", {F::TessellationShader, F::GeometryShader}, tssvMemory), createTssvMethod},
      {stencilTraits(Method::TssvTriangleTwoPass, "tssv-triangle-two-pass", {F::TessellationShader, F::GeometryShader}, gssvMemory),
       [](const MethodSetup& s) { return createTssvTriangleMethod(s, TrianglePasses::Two); }},
      {stencilTraits(Method::TssvTriangleSinglePass, "tssv-triangle-single-pass", {F::TessellationShader}, gssvMemory),
       [](const MethodSetup& s) { return createTssvTriangleMethod(s, TrianglePasses::Single); }},
      {shadowMapTraits(Method::Sm, "sm", {O::SpotDirection, O::SpotFov}, smMemory), createSmMethod},
      {shadowMapTraits(Method::Cube, "cube", {O::CubeCulling}, cubeMemory), createCubeMethod},
      {shadowMapTraits(Method::Dpsm, "dpsm", {O::ParaboloidCulling}, dpsmMemory), createDpsmMethod},
      {deviceTraits(Method::Ptsv, "ptsv", MethodFamily::ViewSampleHierarchy, {},
                    {O::PtsvBranching, O::PtsvClosedParts, O::MemoryBudget}, ptsvMemoryEstimate),
       createPtsvMethod},
      {deviceTraits(Method::Cptsv, "cptsv", MethodFamily::ViewSampleHierarchy, {},
                    {O::PtsvBranching, O::CptsvMemoryReduction, O::CptsvHierarchy, O::PtsvClosedParts, O::MemoryBudget},
                    cptsvMemoryEstimate),
       createCptsvMethod},
      {deviceTraits(Method::Mtsv, "mtsv", MethodFamily::ShadowVolume, {}, {}, mtsvMemoryEstimate), createMtsvMethod},
      {deviceTraits(Method::Dpsv, "dpsv", MethodFamily::ShadowPlaneTree, {F::SubgroupBallot, F::BufferDeviceAddress},
                    {O::DpsvTraversal, O::DpsvCoherent, O::DpsvClosedParts, O::MemoryBudget}, dpsvMemoryEstimate),
       createDpsvMethod},
      {deviceTraits(Method::Dpm, "dpm", MethodFamily::LightSpaceGrid, {}, {O::DpmSize, O::DpmClosedParts}, dpmMemoryEstimate), createDpmMethod},
      {deviceTraits(Method::Ofts, "ofts", MethodFamily::LightSpaceGrid, {}, {O::OftsSize, O::OftsDepthBound, O::OftsCoverage, O::OftsHeatSize, O::OftsReprojectionThreshold, O::OftsReprojectionRectangles, O::OftsClosedParts}, oftsMemoryEstimate), createOftsMethod},
  });
  return entries;
}

std::vector<DeviceFeature> missingFeatures(const Context& context, const MethodTraits& traits) {
  std::vector<DeviceFeature> missing;
  for (const DeviceFeature f : traits.features)
    if (!context.features().has(f)) missing.push_back(f);
  return missing;
}

std::unique_ptr<ShadowMethod> createMethod(const Context& context, SceneResources& scene, const GBufferPass& gbuffer,
                                           const MethodOptions& options) {
  const MethodTraits& traits = findMethod(options.method);
  const MethodEntry* entry = &methodRegistry().at(uint32_t(options.method));
  if (!entry->create)
    throw InputError(input::kMethod, fmt::format("method {} runs on the CPU, not on a Vulkan device", traits.name));
  for (const OptionSchema& schema : methodOptionSchemas()) {
    const std::string value = optionValue(options, schema.option);
    if (!traits.takes(schema.option) && value != schema.defaultValue)
      throw OptionError(schema.option, fmt::format("method {} does not take it", traits.name));
    // A library caller's value gets the check the CLI's spelling does.
    MethodOptions checked = options;
    if (traits.takes(schema.option)) setOptionValue(checked, schema.option, value);
  }
  const std::vector<DeviceFeature> missing = missingFeatures(context, traits);
  if (!missing.empty())
    throw UnsupportedError(fmt::format("method {} needs {}", traits.name, featureName(missing.front())));
  return entry->create(MethodSetup{context, scene, gbuffer, options});
}

}  // namespace sombra::gpu

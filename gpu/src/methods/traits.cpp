#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "methods/registry.hpp"
#include "sombra/gpu/methods.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {

const std::vector<DeviceFeature>& deviceFeatures() {
  static const std::vector<DeviceFeature> features = {
      DeviceFeature::RayQuery,       DeviceFeature::AccelerationStructure, DeviceFeature::BufferDeviceAddress,
      DeviceFeature::DepthClamp,     DeviceFeature::ShaderClipDistance,    DeviceFeature::GeometryShader,
      DeviceFeature::TessellationShader, DeviceFeature::SubgroupBallot, DeviceFeature::SubgroupArithmetic,
      DeviceFeature::ConservativeRasterization};
  return features;
}

const char* featureName(DeviceFeature feature) {
  switch (feature) {
    case DeviceFeature::RayQuery: return "rayQuery";
    case DeviceFeature::AccelerationStructure: return "accelerationStructure";
    case DeviceFeature::BufferDeviceAddress: return "bufferDeviceAddress";
    case DeviceFeature::DepthClamp: return "depthClamp";
    case DeviceFeature::ShaderClipDistance: return "shaderClipDistance";
    case DeviceFeature::GeometryShader: return "geometryShader";
    case DeviceFeature::TessellationShader: return "tessellationShader";
    case DeviceFeature::SubgroupBallot: return "subgroupBallot";
    case DeviceFeature::SubgroupArithmetic: return "subgroupArithmetic";
    case DeviceFeature::ConservativeRasterization: return "conservativeRasterization";
  }
  throw std::logic_error("unknown device feature");
}

const std::vector<std::string>& deviceFeatureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const DeviceFeature f : deviceFeatures()) n.emplace_back(featureName(f));
    return n;
  }();
  return names;
}

std::optional<DeviceFeature> parseDeviceFeature(const std::string& name) {
  for (const DeviceFeature f : deviceFeatures())
    if (name == featureName(f)) return f;
  return std::nullopt;
}

const char* familyName(MethodFamily family) {
  switch (family) {
    case MethodFamily::Reference: return "reference";
    case MethodFamily::RayTraced: return "ray-traced";
    case MethodFamily::ShadowVolume: return "shadow-volume";
    case MethodFamily::ShadowMap: return "shadow-map";
    case MethodFamily::ViewSampleHierarchy: return "view-sample-hierarchy";
    case MethodFamily::ShadowPlaneTree: return "shadow-plane-tree";
    case MethodFamily::LightSpaceGrid: return "light-space-grid";
  }
  throw std::logic_error("unknown method family");
}

const std::vector<OptionSchema>& methodOptionSchemas() {
  static const std::vector<OptionSchema> schemas = {
      {MethodOption::Counting, "--counting", {"auto", "zpass", "zfail"}, "auto",
       "Stencil methods: z-pass (Heidmann, from the camera's own count, no caps) or z-fail with caps; auto takes "
       "z-pass, which the camera's count makes exact everywhere",
       ""},
      {MethodOption::RtRebuild, "--rt-rebuild", {"once", "every-frame"}, "once",
       "rt: build the acceleration structures once or every frame", ""},
      {MethodOption::Algorithm, "--algorithm", {"naive", "robust3", "reference-edge"}, "reference-edge",
       "cpusv: CPU silhouette algorithm", ""},
      {MethodOption::Kernel, "--kernel", {"scalar", "simd", "threads", "opencl"}, "threads",
       "cpusv: CPU silhouette kernel (opencl: the OpenCL C kernel on the first OpenCL platform)", ""},
      {MethodOption::VolumeCounter, "--volume-counter", {"auto", "stencil", "float"}, "auto",
       "Stencil methods: count volumes in the 8-bit stencil, in a float colour attachment (exact beyond 255 "
       "overlapping volumes), or choose per light from a bound on the overlap",
       ""},
      {MethodOption::SmSize, "--sm-size", {}, "1024",
       "Shadow maps: texels per side of each face or paraboloid, a power of two from 256 to 8192", "N"},
      {MethodOption::SmDepthFormat, "--sm-depth-format", {"d32", "d16"}, "d32",
       "Shadow maps: depth format (D32_SFLOAT or D16_UNORM)", ""},
      {MethodOption::DepthBias, "--depth-bias", {}, "1",
       "Shadow maps: constant depth bias, in units of the depth format's resolution", "B"},
      {MethodOption::SlopeBias, "--slope-bias", {}, "2",
       "Shadow maps: slope-scaled depth bias (times the depth slope per texel)", "B"},
      {MethodOption::NormalOffset, "--normal-offset", {}, "1",
       "Shadow maps: samples move along their normal by this many texel footprints before the lookup", "T"},
      {MethodOption::SpotDirection, "--spot-direction", {}, "",
       "sm: direction of the spot frustum from the light (default: towards the scene's centre)", "X,Y,Z"},
      {MethodOption::SpotFov, "--spot-fov", {}, "90", "sm: full angle of the square spot frustum, degrees (0, 170]",
       "DEG"},
      {MethodOption::CubeCulling, "--cube-culling", {"none", "objects", "efc"}, "efc",
       "cube: all six faces of every mesh (Cube6), meshes culled per face by bounding spheres (Optim), and faces "
       "outside the view frustum culled too (Optim+EFC)",
       ""},
      {MethodOption::ParaboloidCulling, "--paraboloid-culling", {"none", "objects", "pc"}, "pc",
       "dpsm: both paraboloids of every mesh, meshes culled per paraboloid by bounding spheres (Optim), and "
       "paraboloids outside the view frustum culled too (Optim+PC)",
       ""},
      {MethodOption::PtsvBranching, "--ptsv-branching", {"8", "16", "32", "64"}, "32",
       "ptsv, cptsv: children per cell of the view-sample hierarchy (the mask is the same for each)", ""},
      {MethodOption::CptsvMemoryReduction, "--cptsv-memory-reduction", {"auto", "on", "off"}, "auto",
       "cptsv: depth clusters in one shared pool (about B / 4 times less memory; a cell whose clusters do not fit "
       "has its samples decided one by one) instead of B slots per cell; auto: on where the slots would take more "
       "than 256 MiB or exceed the budget or the device",
       ""},
      {MethodOption::MemoryBudget, "--memory-budget", {}, "0",
       "ptsv, cptsv, dpsv: the most MiB the method may allocate, checked against its memory plan before allocating "
       "(0: only the device's limits)",
       "MIB"},
      {MethodOption::DpsvTraversal, "--dpsv-traversal", {"stack", "hybrid", "stackless"}, "stack",
       "dpsv: traversal of the TOP tree per view sample: a long stack (the fastest on lavapipe), a short one that "
       "goes on stacklessly when full, or none (the mask is the same for each)",
       ""},
      {MethodOption::DpsvCoherent, "--dpsv-coherent", {"on", "off"}, "on",
       "dpsv: the samples of a subgroup traverse the top of the tree together, node by node, while the "
       "traversal's stack lasts, each deciding only the nodes it visits alone (off: each sample alone); the mask "
       "is the same for each",
       ""},
      {MethodOption::DpmSize, "--dpm-size", {}, "512",
       "dpm: texels per side of each light-space face (six for a point light, one orthographic face for a "
       "directional light), a power of two from 16 to 4096; the mask is the same for each",
       "N"},
      {MethodOption::OftsSize, "--ofts-size", {}, "512",
       "ofts: texels per side of each face of the irregular z-buffer's heads (six for a point light, one "
       "orthographic face for a directional light), a power of two from 16 to 4096; the mask is the same for each",
       "N"},
      {MethodOption::HssvIds, "--hssv-ids", {"compressed", "expanded"}, "compressed",
       "hssv: the octree's delta-coded edge IDs on the GPU as nibble varints, decoded by the silhouette kernel, or "
       "expanded to one uint32 each (about 2.7 times the memory; the mask is the same for each)",
       ""},
      {MethodOption::GBufferPlanes, "--gbuffer-planes", {"vertex", "fragment"}, "vertex",
       "Every Vulkan method: the G-buffer pass computes each triangle's plane once per vertex of a non-indexed draw "
       "and passes it flat, or in every fragment from the scene buffers (the G-buffer is the same bit for bit)",
       ""},
      {MethodOption::ShadingGroup, "--shading-group", {"64x1", "8x8"}, "64x1",
       "Every Vulkan method: work-group shape of the shading pass, 64 pixels of one row or 8x8 pixels (the shaded "
       "image is the same)",
       ""},
      {MethodOption::Extrusion, "--extrusion", {"finite", "infinite"}, "finite",
       "Stencil methods with separate sides: under z-pass, clip the sides to the scene's box where the camera "
       "sees it from inside (finite) or rasterize them to infinity",
       ""},
      {MethodOption::Scissor, "--scissor", {"box", "off"}, "box",
       "Stencil methods: draw the volumes within the scene's box as the camera projects it, or in the whole image",
       ""},
      {MethodOption::OftsDepthBound, "--ofts-depth-bound", {"on", "off"}, "on",
       "ofts: the depth-buffer initialisation: per texel the farthest of its samples from the light, and the "
       "traversal skips texels whose samples are all certainly nearer the light than the triangle (the mask is the "
       "same)",
       ""},
      {MethodOption::OftsCoverage, "--ofts-coverage", {"auto", "compute", "raster"}, "auto",
       "ofts: how each triangle finds its texels: a compute shader walks its conservative coverage, or it is "
       "rasterized into the faces' grids (VK_EXT_conservative_rasterization where the device has it, else "
       "triangles enlarged in a geometry shader); auto: compute (the fastest on lavapipe; `sombra methods` says "
       "which runs); the mask is the same for each",
       ""},
      {MethodOption::OftsHeatSize, "--ofts-heat-size", {}, "512",
       "ofts: texels per side of each face of the heat map (samples per texel) that the reprojection reads, a "
       "power of two from 16 to 4096",
       "N"},
      {MethodOption::OftsReprojectionThreshold, "--ofts-reprojection-threshold", {}, "0",
       "ofts: per active face, the samples in the rectangle of heat texels holding more than N samples get a "
       "second list head layer of --ofts-size texels over that rectangle only (finer texels, shorter lists); "
       "0: off; compute coverage only; the mask is the same for each",
       "N"},
  };
  return schemas;
}

const OptionSchema& optionSchema(MethodOption option) {
  for (const OptionSchema& s : methodOptionSchemas())
    if (s.option == option) return s;
  throw std::logic_error("unknown method option");
}

bool MethodTraits::takes(MethodOption option) const {
  return std::find(options.begin(), options.end(), option) != options.end();
}

const std::vector<MethodTraits>& methodTraits() {
  static const std::vector<MethodTraits> traits = [] {
    std::vector<MethodTraits> t;
    for (const MethodEntry& entry : methodRegistry()) t.push_back(entry.traits);
    return t;
  }();
  return traits;
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const MethodTraits& t : methodTraits()) n.push_back(t.name);
    return n;
  }();
  return names;
}

const MethodTraits& findMethod(const std::string& name) {
  for (const MethodTraits& t : methodTraits())
    if (t.name == name) return t;
  throw InputError("--method", fmt::format("unknown method '{}'; available: {}", name, fmt::join(methodNames(), ", ")));
}

}  // namespace sombra::gpu

// The reflection of MethodOptions: one table per option struct, one row per option, which gives
// its name, the member it sets, the spelling of each value, its help and, from MethodOptions{},
// its default. Every spelling is parsed and every choice checked here, once.
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "sombra/gpu/method_options.hpp"
#include "sombra/util/float_text.hpp"
#include "view_samples/view_sample_hierarchy.hpp"

namespace sombra::gpu {
namespace {

using O = MethodOption;

struct OptionRow {
  OptionSchema schema;
  std::function<std::string(const MethodOptions&)> get;
  std::function<void(MethodOptions&, const std::string&)> set;
};

// The member an option sets, as a lambda that works on MethodOptions and const MethodOptions.
#define SOMBRA_MEMBER(path) [](auto& o) -> auto& { return o.path; }

std::vector<float> parseNumbers(MethodOption option, const std::string& text) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    float v = 0.0f;
    const std::string problem = parseFloat(item, v);
    if (!problem.empty()) throw OptionError(option, fmt::format("'{}' {}", item, problem));
    values.push_back(v);
  }
  return values;
}

// A choice among named values of type T (an enum, a bool, a number), spelled as `names` lists
// them; the first of them is not the default unless the struct says so.
template <class T, class Member>
OptionRow choice(MethodOption option, const char* name, Member member, std::vector<std::pair<T, std::string>> names,
                 const char* help) {
  OptionRow row;
  row.schema = {option, name, std::string("--") + name, {}, "", help, ""};
  for (const auto& [value, spelling] : names) row.schema.choices.push_back(spelling);
  row.get = [option, member, names](const MethodOptions& o) {
    for (const auto& [value, spelling] : names)
      if (member(o) == value) return spelling;
    throw OptionError(option, "holds none of its values");
  };
  row.set = [option, member, names](MethodOptions& o, const std::string& text) {
    for (const auto& [value, spelling] : names)
      if (spelling == text) {
        member(o) = value;
        return;
      }
    std::vector<std::string> all;
    for (const auto& [value, spelling] : names) all.push_back(spelling);
    throw OptionError(option, fmt::format("'{}' is none of {}", text, fmt::join(all, ", ")));
  };
  return row;
}

template <class Member>
OptionRow onOff(MethodOption option, const char* name, Member member, const char* help) {
  return choice<bool>(option, name, member, {{true, "on"}, {false, "off"}}, help);
}

// A method's --*-closed-parts switch (on by default; docs/EXACTNESS.md, "Closed parts"): `what` the
// method does with the triangles a light's closed parts drop, `off` what it does instead.
template <class Member>
OptionRow closedParts(MethodOption option, const char* name, Member member, const char* what, const char* off) {
  const std::string help = fmt::format(
      "{} (on, the default: a closed, consistently wound, embedded part keeps only its triangles facing the light, "
      "or only those facing away where the light is inside it; docs/EXACTNESS.md, \"Closed parts\"); {}; the mask "
      "is the same for each",
      what, off);
  return onOff(option, name, member, help.c_str());
}

// A whole number of at most `digits` decimal digits (so that it fits its member), counting `unit`.
template <class Member>
OptionRow wholeNumber(MethodOption option, const char* name, Member member, const char* valueName, size_t digits,
                      const char* unit, const char* help) {
  OptionRow row;
  row.schema = {option, name, std::string("--") + name, {}, "", help, valueName};
  row.get = [member](const MethodOptions& o) { return std::to_string(member(o)); };
  row.set = [option, member, digits, unit](MethodOptions& o, const std::string& text) {
    if (text.empty() || text.size() > digits || text.find_first_not_of("0123456789") != std::string::npos)
      throw OptionError(option, fmt::format("expected a whole number of {}, got '{}'", unit, text));
    using T = std::remove_reference_t<decltype(member(o))>;
    member(o) = T(std::stoull(text));
  };
  return row;
}

template <class Member>
OptionRow number(MethodOption option, const char* name, Member member, const char* valueName, const char* help) {
  OptionRow row;
  row.schema = {option, name, std::string("--") + name, {}, "", help, valueName};
  row.get = [member](const MethodOptions& o) { return fmt::format("{}", member(o)); };
  row.set = [option, member](MethodOptions& o, const std::string& text) {
    const std::vector<float> v = parseNumbers(option, text);
    if (v.size() != 1) throw OptionError(option, fmt::format("expected one number, got '{}'", text));
    member(o) = v.front();
  };
  return row;
}

// A direction x,y,z of non-zero length, or "" for none.
template <class Member>
OptionRow direction(MethodOption option, const char* name, Member member, const char* help) {
  OptionRow row;
  row.schema = {option, name, std::string("--") + name, {}, "", help, "X,Y,Z"};
  row.get = [member](const MethodOptions& o) -> std::string {
    if (!member(o)) return "";
    const glm::vec3& d = *member(o);
    return fmt::format("{},{},{}", d.x, d.y, d.z);
  };
  row.set = [option, member](MethodOptions& o, const std::string& text) {
    if (text.empty()) {
      member(o).reset();
      return;
    }
    const std::vector<float> v = parseNumbers(option, text);
    if (v.size() != 3) throw OptionError(option, fmt::format("expected x,y,z, got '{}'", text));
    const glm::vec3 d(v[0], v[1], v[2]);
    if (!(glm::length(d) > 0.0f)) throw OptionError(option, "the spot direction has zero length");
    member(o) = d;
  };
  return row;
}

std::vector<OptionRow> stencilTable() {
  using S = StencilOptions;
  return {
      choice<S::Counting>(O::Counting, "counting", SOMBRA_MEMBER(stencil.counting),
                          {{S::Counting::Auto, "auto"}, {S::Counting::ZPass, "zpass"}, {S::Counting::ZFail, "zfail"}},
                          "Stencil methods: z-pass (Heidmann, from the camera's own count, no caps) or z-fail with "
                          "caps; auto takes z-pass, which the camera's count makes exact everywhere"),
      choice<S::VolumeCounter>(O::VolumeCounter, "volume-counter", SOMBRA_MEMBER(stencil.volumeCounter),
                               {{S::VolumeCounter::Auto, "auto"},
                                {S::VolumeCounter::Stencil, "stencil"},
                                {S::VolumeCounter::Float, "float"}},
                               "Stencil methods: count volumes in the 8-bit stencil, in a float colour attachment "
                               "(exact beyond 255 overlapping volumes), or choose per light from a bound on the overlap"),
      choice<S::Extrusion>(O::Extrusion, "extrusion", SOMBRA_MEMBER(stencil.extrusion),
                           {{S::Extrusion::Finite, "finite"}, {S::Extrusion::Infinite, "infinite"}},
                           "Stencil methods with separate sides: under z-pass, clip the sides to the scene's box "
                           "where the camera sees it from inside (finite) or rasterize them to infinity"),
      choice<S::Scissor>(O::Scissor, "scissor", SOMBRA_MEMBER(stencil.scissor),
                         {{S::Scissor::Box, "box"}, {S::Scissor::Off, "off"}},
                         "Stencil methods: draw the volumes within the scene's box as the camera projects it, or in "
                         "the whole image"),
  };
}

std::vector<OptionRow> shadowMapTable() {
  using S = ShadowMapOptions;
  return {
      wholeNumber(O::SmSize, "sm-size", SOMBRA_MEMBER(shadowMap.size), "N", 9, "texels",
                  "Shadow maps: texels per side of each face or paraboloid, a power of two from 256 to 8192"),
      choice<S::DepthFormat>(O::SmDepthFormat, "sm-depth-format", SOMBRA_MEMBER(shadowMap.depthFormat),
                             {{S::DepthFormat::D32, "d32"}, {S::DepthFormat::D16, "d16"}},
                             "Shadow maps: depth format (D32_SFLOAT or D16_UNORM)"),
      number(O::DepthBias, "depth-bias", SOMBRA_MEMBER(shadowMap.depthBias), "B",
             "Shadow maps: constant depth bias, in units of the depth format's resolution"),
      number(O::SlopeBias, "slope-bias", SOMBRA_MEMBER(shadowMap.slopeBias), "B",
             "Shadow maps: slope-scaled depth bias (times the depth slope per texel)"),
      number(O::NormalOffset, "normal-offset", SOMBRA_MEMBER(shadowMap.normalOffset), "T",
             "Shadow maps: samples move along their normal by this many texel footprints before the lookup"),
      direction(O::SpotDirection, "spot-direction", SOMBRA_MEMBER(shadowMap.spotDirection),
                "sm: direction of the spot frustum from the light (default: towards the scene's centre)"),
      number(O::SpotFov, "spot-fov", SOMBRA_MEMBER(shadowMap.spotFovDegrees), "DEG",
             "sm: full angle of the square spot frustum, degrees (0, 170]"),
      choice<S::Culling>(O::CubeCulling, "cube-culling", SOMBRA_MEMBER(shadowMap.cubeCulling),
                         {{S::Culling::None, "none"}, {S::Culling::Objects, "objects"}, {S::Culling::Frustum, "efc"}},
                         "cube: all six faces of every mesh (Cube6), meshes culled per face by bounding spheres "
                         "(Optim), and faces outside the view frustum culled too (Optim+EFC)"),
      choice<S::Culling>(O::ParaboloidCulling, "paraboloid-culling", SOMBRA_MEMBER(shadowMap.paraboloidCulling),
                         {{S::Culling::None, "none"}, {S::Culling::Objects, "objects"}, {S::Culling::Frustum, "pc"}},
                         "dpsm: both paraboloids of every mesh, meshes culled per paraboloid by bounding spheres "
                         "(Optim), and paraboloids outside the view frustum culled too (Optim+PC)"),
  };
}

std::vector<OptionRow> viewSampleTable() {
  using S = ViewSampleOptions;
  std::vector<std::pair<uint32_t, std::string>> branching;
  for (const uint32_t b : kBranchingFactors) branching.emplace_back(b, std::to_string(b));
  return {
      choice<uint32_t>(O::PtsvBranching, "ptsv-branching", SOMBRA_MEMBER(viewSamples.branching), branching,
                       "ptsv, cptsv: children per cell of the view-sample hierarchy (the mask is the same for each)"),
      choice<S::MemoryReduction>(
          O::CptsvMemoryReduction, "cptsv-memory-reduction", SOMBRA_MEMBER(viewSamples.memoryReduction),
          {{S::MemoryReduction::Auto, "auto"}, {S::MemoryReduction::On, "on"}, {S::MemoryReduction::Off, "off"}},
          "cptsv: depth clusters in one shared pool (about B / 4 times less memory; a cell whose clusters do not fit "
          "has its samples decided one by one) instead of B slots per cell; auto: on where the slots would take more "
          "than 256 MiB or exceed the budget or the device"),
      choice<S::Hierarchy>(
          O::CptsvHierarchy, "cptsv-hierarchy", SOMBRA_MEMBER(viewSamples.hierarchy),
          {{S::Hierarchy::Tiles, "tiles"}, {S::Hierarchy::Morton, "morton"}},
          "cptsv: the view-sample hierarchy: screen tiles with depth clusters under the lowest ones, or the "
          "thesis' (Sintorn et al. 2014), the clusters sorted by the Morton key of tile and depth slice and grouped "
          "B at a time in that order, so that every level separates depths (the mask is the same for each)"),
      closedParts(O::PtsvClosedParts, "ptsv-closed-parts", SOMBRA_MEMBER(viewSamples.closedParts),
                  "ptsv, cptsv: no shadow frustum and no traversal for the triangles of each closed part that the "
                  "light provably does not need",
                  "off traverses every triangle"),
  };
}

std::vector<OptionRow> dpsvTable() {
  using S = DpsvOptions;
  return {
      choice<S::Traversal>(O::DpsvTraversal, "dpsv-traversal", SOMBRA_MEMBER(dpsv.traversal),
                           {{S::Traversal::Stack, "stack"},
                            {S::Traversal::Hybrid, "hybrid"},
                            {S::Traversal::Stackless, "stackless"}},
                           "dpsv: traversal of the TOP tree per view sample: a long stack (the fastest on lavapipe), "
                           "a short one that goes on stacklessly when full, or none (the mask is the same for each)"),
      onOff(O::DpsvCoherent, "dpsv-coherent", SOMBRA_MEMBER(dpsv.coherent),
            "dpsv: the samples of a subgroup traverse the top of the tree together, node by node, while the "
            "traversal's stack lasts, each deciding only the nodes it visits alone (off, the default: each sample "
            "alone, the faster on lavapipe); the mask is the same for each"),
      closedParts(O::DpsvClosedParts, "dpsv-closed-parts", SOMBRA_MEMBER(dpsv.closedParts),
                  "dpsv: leave out of the tree the triangles of each closed part that the light provably does not "
                  "need",
                  "off keeps every triangle"),
  };
}

std::vector<OptionRow> lightGridTable() {
  using S = LightGridOptions;
  return {
      wholeNumber(O::DpmSize, "dpm-size", SOMBRA_MEMBER(lightGrid.dpmSize), "N", 9, "texels",
                  "dpm: texels per side of each light-space face (six for a point light, one orthographic face for "
                  "a directional light), a power of two from 16 to 4096; the mask is the same for each"),
      closedParts(O::DpmClosedParts, "dpm-closed-parts", SOMBRA_MEMBER(lightGrid.dpmClosedParts),
                  "dpm: the triangles of each closed part that the light provably does not need are in no texel's "
                  "list and decide no sample",
                  "off lists every triangle"),
      wholeNumber(O::OftsSize, "ofts-size", SOMBRA_MEMBER(lightGrid.oftsSize), "N", 9, "texels",
                  "ofts: texels per side of each face of the irregular z-buffer's heads (six for a point light, one "
                  "orthographic face for a directional light), a power of two from 16 to 4096; the mask is the same "
                  "for each"),
      onOff(O::OftsDepthBound, "ofts-depth-bound", SOMBRA_MEMBER(lightGrid.oftsDepthBound),
            "ofts: the depth-buffer initialisation: per texel the farthest of its samples from the light, and the "
            "traversal skips texels whose samples are all certainly nearer the light than the triangle (the mask is "
            "the same)"),
      choice<S::Coverage>(O::OftsCoverage, "ofts-coverage", SOMBRA_MEMBER(lightGrid.oftsCoverage),
                          {{S::Coverage::Auto, "auto"}, {S::Coverage::Compute, "compute"}, {S::Coverage::Raster, "raster"}},
                          "ofts: how each triangle finds its texels: a compute shader walks its conservative coverage, "
                          "or it is rasterized into the faces' grids (VK_EXT_conservative_rasterization where the "
                          "device has it, else triangles enlarged in a geometry shader); auto: compute (the fastest "
                          "on lavapipe; `sombra methods` says which runs); the mask is the same for each"),
      wholeNumber(O::OftsHeatSize, "ofts-heat-size", SOMBRA_MEMBER(lightGrid.oftsHeatSize), "N", 9, "texels",
                  "ofts: texels per side of each face of the heat map (samples per texel) that the reprojection "
                  "reads, a power of two from 16 to 4096"),
      wholeNumber(O::OftsReprojectionThreshold, "ofts-reprojection-threshold",
                  SOMBRA_MEMBER(lightGrid.oftsReprojectionThreshold), "N", 9, "samples",
                  "ofts: per active face, the samples in the rectangle of heat texels holding more than N samples get "
                  "a second list head layer of --ofts-size texels over that rectangle only (finer texels, shorter "
                  "lists); 0: off; compute coverage only; the mask is the same for each"),
      choice<uint32_t>(O::OftsReprojectionRectangles, "ofts-reprojection-rectangles",
                       SOMBRA_MEMBER(lightGrid.oftsReprojectionRectangles),
                       {{1u, "1"}, {4u, "4"}, {9u, "9"}, {16u, "16"}},
                       "ofts: with --ofts-reprojection-threshold, up to K reprojected rectangles per face: the "
                       "rectangle of heat texels over the threshold cut into sqrt(K) x sqrt(K) equal parts, each "
                       "part's heat texels over the threshold bounded by a rectangle of its own with its own list "
                       "head layer of --ofts-size texels (lists far apart on a face each get fine texels); a sample "
                       "joins the first rectangle holding it; the mask is the same for each"),
      closedParts(O::OftsClosedParts, "ofts-closed-parts", SOMBRA_MEMBER(lightGrid.oftsClosedParts),
                  "ofts: no traversal for the triangles of each closed part that the light provably does not need",
                  "off traverses every triangle"),
  };
}

std::vector<OptionRow> hssvTable() {
  using S = HssvOptions;
  return {
      choice<S::Ids>(O::HssvIds, "hssv-ids", SOMBRA_MEMBER(hssv.ids),
                     {{S::Ids::Compressed, "compressed"}, {S::Ids::Expanded, "expanded"}},
                     "hssv: the octree's edge IDs on the GPU in blocks of up to 64 bit-packed offsets from each "
                     "block's first, decoded by the silhouette kernel one per invocation, or expanded to one uint32 "
                     "each (about twice the memory; the mask is the same for each)"),
      choice<S::Hierarchy>(O::HssvHierarchy, "hssv-hierarchy", SOMBRA_MEMBER(hssv.hierarchy),
                           {{S::Hierarchy::Octree, "octree"}, {S::Hierarchy::Clusters, "clusters"},
                            {S::Hierarchy::Auto, "auto"}},
                           "hssv: what bounds the edges each light's silhouette tests: the thesis' octree, clusters of "
                           "64 edges skipped where the box of their planes proves that none is a silhouette edge, or "
                           "per light (auto: clusters for directional lights and point lights outside the octree's box, "
                           "the octree inside it); the mask is the same for each"),
  };
}

std::vector<OptionRow> rtTable() {
  using S = RtOptions;
  return {
      choice<S::Rebuild>(O::RtRebuild, "rt-rebuild", SOMBRA_MEMBER(rt.rebuild),
                         {{S::Rebuild::Once, "once"}, {S::Rebuild::EveryFrame, "every-frame"}},
                         "rt: build the acceleration structures once or every frame"),
  };
}

std::vector<OptionRow> cpusvTable() {
  using A = MultiplicityAlgorithm;
  using K = SilhouetteKernel;
  std::vector<std::pair<A, std::string>> algorithms;
  for (const A a : {A::Naive, A::Robust3, A::ReferenceEdge}) algorithms.emplace_back(a, toString(a));
  std::vector<std::pair<K, std::string>> kernels;
  for (const K k : {K::Scalar, K::Simd, K::Threads, K::OpenCl}) kernels.emplace_back(k, toString(k));
  return {
      choice<A>(O::Algorithm, "algorithm", SOMBRA_MEMBER(cpusv.algorithm), algorithms,
                "cpusv: CPU silhouette algorithm"),
      choice<K>(O::Kernel, "kernel", SOMBRA_MEMBER(cpusv.kernel), kernels,
                "cpusv: CPU silhouette kernel (opencl: the OpenCL C kernel on the first OpenCL platform)"),
  };
}

std::vector<OptionRow> frameTable() {
  using S = FrameOptions;
  return {
      choice<S::GBufferPlanes>(O::GBufferPlanes, "gbuffer-planes", SOMBRA_MEMBER(frame.gbufferPlanes),
                               {{S::GBufferPlanes::Vertex, "vertex"},
                                {S::GBufferPlanes::Fragment, "fragment"},
                                {S::GBufferPlanes::Visibility, "visibility"}},
                               "Every Vulkan method: the G-buffer pass computes each triangle's plane once per vertex "
                               "of a non-indexed draw and passes it flat, in every fragment from the scene buffers, or "
                               "once per pixel in a compute pass after a visibility pass of depth and triangle index "
                               "(the G-buffer is the same bit for bit)"),
      choice<S::ShadingGroup>(O::ShadingGroup, "shading-group", SOMBRA_MEMBER(frame.shadingGroup),
                              {{S::ShadingGroup::Row64, "64x1"}, {S::ShadingGroup::Tile8x8, "8x8"},
                               {S::ShadingGroup::Fragment, "fragment"}},
                              "Every Vulkan method: the shading pass as a compute pass of work groups of 64 pixels of "
                              "one row or of 8x8 pixels, or as a fragment pass of one triangle over the image (the "
                              "shaded image is the same)"),
  };
}

// MethodOptions' own: the budget that several families share.
std::vector<OptionRow> methodTable() {
  return {
      wholeNumber(O::MemoryBudget, "memory-budget", SOMBRA_MEMBER(memoryBudgetMiB), "MIB", 12, "MiB",
                  "ptsv, cptsv, dpsv: the most MiB the method may allocate, checked against its memory plan before "
                  "allocating (0: only the device's limits)"),
  };
}

#undef SOMBRA_MEMBER

// Every row in the order of the enum, its default read from MethodOptions{}.
const std::vector<OptionRow>& optionRows() {
  static const std::vector<OptionRow> rows = [] {
    std::vector<OptionRow> all;
    for (auto table : {stencilTable, shadowMapTable, viewSampleTable, dpsvTable, lightGridTable, hssvTable, rtTable,
                       cpusvTable, frameTable, methodTable})
      for (OptionRow& row : table()) all.push_back(std::move(row));
    std::sort(all.begin(), all.end(), [](const OptionRow& a, const OptionRow& b) {
      return uint32_t(a.schema.option) < uint32_t(b.schema.option);
    });
    const MethodOptions defaults;
    for (uint32_t i = 0; i < all.size(); ++i) {
      if (uint32_t(all[i].schema.option) != i) throw std::logic_error("an option without a row, or with two");
      all[i].schema.defaultValue = all[i].get(defaults);
    }
    return all;
  }();
  return rows;
}

const OptionRow& optionRow(MethodOption option) {
  const std::vector<OptionRow>& rows = optionRows();
  if (uint32_t(option) >= rows.size()) throw std::logic_error("unknown method option");
  return rows[uint32_t(option)];
}

}  // namespace

const std::vector<OptionSchema>& methodOptionSchemas() {
  static const std::vector<OptionSchema> schemas = [] {
    std::vector<OptionSchema> s;
    for (const OptionRow& row : optionRows()) s.push_back(row.schema);
    return s;
  }();
  return schemas;
}

const OptionSchema& optionSchema(MethodOption option) { return optionRow(option).schema; }

const OptionSchema* findOptionSchema(const std::string& name) {
  for (const OptionSchema& s : methodOptionSchemas())
    if (s.name == name) return &s;
  return nullptr;
}

std::string optionValue(const MethodOptions& options, MethodOption option) { return optionRow(option).get(options); }

void setOptionValue(MethodOptions& options, MethodOption option, const std::string& value) {
  optionRow(option).set(options, value);
}

OptionError::OptionError(MethodOption option, const std::string& problem)
    : InputError("option " + optionSchema(option).name, problem), option_(option), problem_(problem) {}

}  // namespace sombra::gpu

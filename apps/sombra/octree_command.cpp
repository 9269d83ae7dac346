// sombra octree build|info|analyze SCENE: the HSSV octree of Ch. 7, its cache file and Table 7.1.
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/core.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "options.hpp"
#include "sombra/octree/analyze.hpp"
#include "sombra/octree/build.hpp"
#include "sombra/octree/cache.hpp"
#include "sombra/util/cache_directory.hpp"
#include "sombra/util/fnv_hash.hpp"
#include "sombra/scene/ground.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli {
namespace {

enum class OctreeAction { Build, Info, Analyze };

struct OctreeOptions {
  std::string scene;
  ImportOptions import;
  uint32_t depth = 4;
  float scale = 1.0f;
  uint64_t budget = 0;
  bool ground = false;
  std::string compression = "bitmask8";
  uint32_t smallGroups = 0;
  uint32_t outsideDepth = 0;
  float outsideFar = 16.0f;
  std::string cache;
  bool json = false;
};

// <scene stem>-<hash of its absolute path>.d<depth>.s<scale>.<compression>[.g<small groups>]
// [.o<outside depth>f<far>].octree in the user's cache directory (created on demand), so that
// two scenes of the same file name do not share one.
std::string defaultCachePath(const OctreeOptions& o) {
  const bool procedural = isProceduralSpec(o.scene);
  std::string stem = procedural ? o.scene : std::filesystem::path(o.scene).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  const std::string source = procedural ? o.scene : std::filesystem::absolute(o.scene).lexically_normal().string();
  Fnv1a64 hash;
  hash.add(source.data(), source.size());
  const std::filesystem::path dir = cacheDirectory();
  createOutputDirectory(dir.string());
  const std::string name =
      fmt::format("{}{}-{:08x}.d{}.s{}.{}{}{}.octree", stem, o.ground ? "-ground" : "", uint32_t(hash.value()), o.depth,
                  o.scale, o.compression, o.smallGroups ? fmt::format(".g{}", o.smallGroups) : std::string(),
                  o.outsideDepth ? fmt::format(".o{}f{}", o.outsideDepth, o.outsideFar) : std::string());
  return (dir / name).string();
}

uint64_t outsideGroups(const OutsideHierarchy& outside) {
  uint64_t groups = 0;
  for (const OutsideFaceTree& face : outside.faces) groups += face.groups.size();
  return groups;
}

void runOctree(OctreeAction action, const OctreeOptions& o) {
  // The build's estimate and cache warnings go to stderr, so stdout holds only the report (or JSON).
  spdlog::set_default_logger(spdlog::stderr_color_mt("octree"));
  OctreeParameters parameters;
  parameters.depth = o.depth;
  parameters.scale = o.scale;
  parameters.compression = parseCompression(o.compression);
  parameters.smallGroupThreshold = o.smallGroups;
  parameters.outsideDepth = o.outsideDepth;
  parameters.outsideFar = o.outsideFar;
  const std::string cachePath = o.cache.empty() ? defaultCachePath(o) : o.cache;

  Scene scene = loadScene(o.scene, o.import);
  if (o.ground) addGroundUnder(scene);
  const EdgeAdjacency adjacency = buildAdjacency(scene);
  OctreeBuildOptions buildOptions;
  buildOptions.budgetBytes = o.budget;

  Timer timer;
  std::optional<double> buildSeconds, outsideSeconds;
  Octree octree;
  if (action == OctreeAction::Build) {
    // Built in two steps to time them apart.
    OctreeParameters octreeOnly = parameters;
    octreeOnly.outsideDepth = 0;
    octree = buildOctree(adjacency, scene.bounds(), octreeOnly, buildOptions);
    buildSeconds = timer.milliseconds() / 1000.0;
    octree.parameters = parameters;
    if (parameters.outsideDepth > 0) {
      Timer outsideTimer;
      octree.outside = buildOutsideHierarchy(adjacency, octree.geometry, parameters);
      outsideSeconds = outsideTimer.milliseconds() / 1000.0;
    }
    writeOctreeFile(cachePath, octree, octreeKey(adjacency, scene.bounds(), parameters));
  } else {
    OctreeSource source = OctreeSource::Cache;
    octree = loadOrBuildOctree(adjacency, scene.bounds(), parameters, cachePath, buildOptions, &source);
    if (source == OctreeSource::Built) buildSeconds = timer.milliseconds() / 1000.0;
  }

  nlohmann::json j = {
      {"scene", scene.name},
      {"edges", adjacency.edgeCount()},
      {"edge_instances", adjacency.instanceCount()},
      {"depth", parameters.depth},
      {"scale", parameters.scale},
      {"compression", toString(parameters.compression)},
      {"small_group_threshold", parameters.smallGroupThreshold},
      {"root_min", toJson(glm::vec3(octree.geometry.rootMin()))},
      {"root_max", toJson(glm::vec3(octree.geometry.rootMax()))},
      {"nodes", octree.geometry.nodeCount()},
      {"groups", octree.groups.size()},
      {"stored_ids", octree.storedIds()},
      {"size_mb", octree.bytes() / 1048576.0},
      {"estimate_mb", estimateOctreeBytes(adjacency.edgeCount(), parameters) / 1048576.0},
      {"cache", cachePath},
      {"build_s", buildSeconds ? nlohmann::json(*buildSeconds) : nlohmann::json(nullptr)},
      {"outside_depth", parameters.outsideDepth},
      {"outside_far", parameters.outsideFar},
      {"outside_cells", parameters.outsideDepth ? 6 * (uint64_t{1} << (3 * parameters.outsideDepth)) : 0},
      {"outside_groups", outsideGroups(octree.outside)},
      {"outside_stored_ids", octree.outside.storedIds()},
      {"outside_size_mb", octree.outside.bytes() / 1048576.0},
      {"outside_build_s", outsideSeconds ? nlohmann::json(*outsideSeconds) : nlohmann::json(nullptr)},
  };
  if (action == OctreeAction::Analyze) {
    const OctreeAnalysis a = analyzeOctree(OctreeExtractor(octree, adjacency));
    j["voxels"] = a.voxels;
    j["pot_avg"] = a.potentialAverage;
    j["sil_avg"] = a.silhouetteAverage;
    j["pot_percent"] = a.potentialPercent;
    j["sil_percent"] = a.silhouettePercent;
  }
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("scene              {}\n", scene.name);
  fmt::print("edges / instances  {} / {}\n", adjacency.edgeCount(), adjacency.instanceCount());
  fmt::print("octree             depth {}, scale {}, {}{}\n", parameters.depth, parameters.scale,
             toString(parameters.compression),
             parameters.smallGroupThreshold ? fmt::format(", groups < {} moved down", parameters.smallGroupThreshold) : "");
  fmt::print("root box           ({:.6g}, {:.6g}, {:.6g}) .. ({:.6g}, {:.6g}, {:.6g})\n", octree.geometry.rootMin().x,
             octree.geometry.rootMin().y, octree.geometry.rootMin().z, octree.geometry.rootMax().x,
             octree.geometry.rootMax().y, octree.geometry.rootMax().z);
  fmt::print("nodes / groups     {} / {}\n", octree.geometry.nodeCount(), octree.groups.size());
  fmt::print("stored IDs         {}\n", octree.storedIds());
  fmt::print("size               {:.2f} MB (Eq. 7.4 estimate {:.2f} MB)\n", octree.bytes() / 1048576.0,
             estimateOctreeBytes(adjacency.edgeCount(), parameters) / 1048576.0);
  fmt::print("build              {}\n", buildSeconds ? fmt::format("{:.2f} s", *buildSeconds) : "read from cache");
  if (parameters.outsideDepth > 0) {
    fmt::print("outside hierarchy  depth {} ({} lowest cells per face), last band from {} half extents\n",
               parameters.outsideDepth, uint64_t{1} << (3 * parameters.outsideDepth), parameters.outsideFar);
    fmt::print("outside groups     {} groups, {} stored IDs, {:.2f} MB{}\n", outsideGroups(octree.outside),
               octree.outside.storedIds(), octree.outside.bytes() / 1048576.0,
               outsideSeconds ? fmt::format(", built in {:.2f} s", *outsideSeconds) : std::string());
  } else {
    fmt::print("outside hierarchy  none (lights outside the box use brute force)\n");
  }
  fmt::print("cache              {}\n", cachePath);
  if (action == OctreeAction::Analyze)
    fmt::print("Table 7.1          Pot Avg {:.0f}  Sil Avg {:.0f}  Pot % {:.2f}  Sil % {:.2f}  ({} voxel centres)\n",
               j["pot_avg"].get<double>(), j["sil_avg"].get<double>(), j["pot_percent"].get<double>(),
               j["sil_percent"].get<double>(), j["voxels"].get<uint64_t>());
}

void addAction(CLI::App& octree, OctreeAction action, const char* name, const char* description) {
  auto options = std::make_shared<OctreeOptions>();
  CLI::App* cmd = octree.add_subcommand(name, description);
  cmd->add_option("scene", options->scene, "Scene file or procedural spec (spheres:NxM, cube-edge, default, ...)")
      ->required();
  addImportOptions(*cmd, options->import);
  addGroundOption(*cmd, options->ground);
  cmd->add_option("--octree-depth", options->depth, "Deepest level (root = 0)")->check(CLI::Range(3u, kMaxOctreeDepth));
  cmd->add_option("--octree-scale", options->scale, "Multiplier of the scene AABB (Sec. 7.2)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--octree-budget", options->budget,
                  "Refuse a build whose Eq. 7.4 estimate exceeds this many bytes (e.g. 4GB; default half of memory)")
      ->transform(CLI::AsSizeValue(false));
  cmd->add_option("--compression", options->compression, "all-siblings | bitmask8")
      ->check(CLI::IsMember({"all-siblings", "bitmask8"}));
  cmd->add_option("--small-groups", options->smallGroups,
                  "Third pass: move partial-mask groups with fewer IDs down to the children (0: off)");
  cmd->add_option("--outside-depth", options->outsideDepth,
                  "Depth of the hierarchy for lights outside the box and directional lights (0: none)")
      ->check(CLI::Range(0u, kMaxOutsideDepth));
  cmd->add_option("--outside-far", options->outsideFar,
                  "Where its last, unbounded distance band begins, in box half extents (> 1)")
      ->check(CLI::Range(1.0f, 0x1p40f));
  cmd->add_option("--cache", options->cache, "Cache file (default <scene>-<path hash>.d<D>.s<S>.<compression>[...].octree in $XDG_CACHE_HOME/sombra "
                  "or ~/.cache/sombra)");
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->callback([action, options] { runOctree(action, *options); });
}

}  // namespace

void addOctreeCommand(CLI::App& app) {
  CLI::App* octree = app.add_subcommand("octree", "HSSV octree of potentially silhouette edges (Ch. 7)");
  octree->require_subcommand(1);
  addAction(*octree, OctreeAction::Build, "build", "Build the octree and write its cache file");
  addAction(*octree, OctreeAction::Info, "info", "Octree size and layout (from the cache when it is valid)");
  addAction(*octree, OctreeAction::Analyze, "analyze",
            "Table 7.1: PE and SE acquired with each lowest-level voxel centre as the light");
}

}  // namespace sombra::cli

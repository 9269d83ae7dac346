#include <algorithm>
#include <map>

#include <fmt/core.h>

#include "commands.hpp"
#include "options.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/topology/analyze.hpp"
#include "sombra/topology/closed_parts.hpp"
#include "sombra/topology/precision.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli {
namespace {

struct InfoOptions {
  std::string scene;
  ImportOptions import;
  ViewOptions view;  // --light, --lights and --ground
  uint32_t maxOpposite = 2;
  bool json = false;
  bool closedParts = false;
};

// The closed parts (sombra/topology/closed_parts.hpp) and what each light drops of them.
struct ClosedPartsReport {
  uint64_t parts = 0, eligibleParts = 0, eligibleTriangles = 0;
  std::map<std::string, uint64_t> notEligible;  // by reason
  struct PerLight {
    glm::vec4 light;
    uint64_t dropped = 0, lightFacing = 0, facingAway = 0, all = 0;  // triangles; parts by rule
  };
  std::vector<PerLight> lights;
  double analysisMs = 0.0, lightsMs = 0.0;
};

ClosedPartsReport reportClosedParts(const Scene& scene, const std::vector<glm::vec4>& lights) {
  ClosedPartsReport r;
  Timer timer;
  const ClosedParts parts(scene);
  r.analysisMs = timer.milliseconds();
  r.parts = parts.parts().size();
  for (const ClosedPart& part : parts.parts()) {
    if (part.status == ClosedPartStatus::eligible) ++r.eligibleParts;
    else ++r.notEligible[closedPartStatusName(part.status)];
  }
  r.eligibleTriangles = parts.eligibleTriangleCount();
  timer.reset();
  for (const glm::vec4& light : lights) {
    ClosedPartsReport::PerLight l{light};
    const std::vector<uint8_t> dropped = parts.dropped(light);
    l.dropped = uint64_t(std::count(dropped.begin(), dropped.end(), uint8_t(1)));
    const std::vector<ClosedPartKeep> keep = parts.keep(light);
    for (uint32_t p = 0; p < keep.size(); ++p) {
      if (parts.parts()[p].status != ClosedPartStatus::eligible) continue;
      ++(keep[p] == ClosedPartKeep::lightFacing  ? l.lightFacing
         : keep[p] == ClosedPartKeep::facingAway ? l.facingAway
                                                 : l.all);
    }
    r.lights.push_back(l);
  }
  r.lightsMs = timer.milliseconds();
  return r;
}

void runInfo(const InfoOptions& o) {
  Timer timer;
  Scene scene = loadScene(o.scene, o.import);
  const std::vector<glm::vec4> lights = applyView(o.view, scene);
  const double loadMs = timer.milliseconds();
  timer.reset();
  const EdgeAdjacency adjacency = buildAdjacency(scene, {o.maxOpposite});
  const double adjacencyMs = timer.milliseconds();
  const TopologyReport r = analyzeTopology(scene, adjacency);
  const CoordinatePrecision precision = analyzePrecision(scene);
  const std::string precisionWarning =
      precision.losesPrecision
          ? fmt::format("warning: {}: coordinates reach {}, where float steps by {}; the shortest edge ({}) spans only "
                        "{:.0f} steps, so its shape and facing are rounded (move the model near the origin)",
                        scene.name, precision.largestCoordinate, precision.spacing, precision.shortestEdge,
                        precision.stepsAcrossShortestEdge)
          : "";
  if (!precisionWarning.empty()) fmt::print(stderr, "{}\n", precisionWarning);
  const ClosedPartsReport closed = o.closedParts ? reportClosedParts(scene, lights) : ClosedPartsReport{};

  if (o.json) {
    nlohmann::json j = {
        {"scene", scene.name},
        {"meshes", scene.meshes.size()},
        {"triangles", r.triangles},
        {"welded_vertices", r.weldedVertices},
        {"unique_edges", r.uniqueEdges},
        {"edges_1_triangle", r.boundaryEdges},
        {"edges_2_triangles", r.manifoldEdges},
        {"edges_over_2_triangles", r.nonManifoldEdges},
        {"degenerate_triangles", r.degenerateTriangles},
        {"same_winding_edges", r.sameWindingEdges},
        {"max_opposite_vertices", r.maxOppositeVertices},
        {"edge_instances", r.edgeInstances},
        {"instance_max_opposite", o.maxOpposite},
        {"bounds", {{"min", toJson(r.bounds.min)}, {"max", toJson(r.bounds.max)}}},
        {"light", toJson(scene.light)},
        {"precision",
         {{"largest_coordinate", precision.largestCoordinate},
          {"float_spacing", precision.spacing},
          {"shortest_edge", precision.shortestEdge},
          {"steps_across_shortest_edge", precision.stepsAcrossShortestEdge},
          {"loses_precision", precision.losesPrecision}}},
        {"time_ms", {{"load", loadMs}, {"adjacency", adjacencyMs}}},
    };
    if (o.closedParts) {
      nlohmann::json perLight = nlohmann::json::array();
      for (const auto& l : closed.lights)
        perLight.push_back({{"light", toJson(l.light)},
                            {"dropped_triangles", l.dropped},
                            {"parts_keeping_light_facing", l.lightFacing},
                            {"parts_keeping_facing_away", l.facingAway},
                            {"eligible_parts_keeping_all", l.all}});
      j["closed_parts"] = {{"parts", closed.parts},
                           {"eligible_parts", closed.eligibleParts},
                           {"eligible_triangles", closed.eligibleTriangles},
                           {"not_eligible", closed.notEligible},
                           {"lights", perLight},
                           {"time_ms", {{"analysis", closed.analysisMs}, {"lights", closed.lightsMs}}}};
    }
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("scene                  {}\n", scene.name);
  fmt::print("meshes                 {}\n", scene.meshes.size());
  fmt::print("triangles              {}\n", r.triangles);
  fmt::print("welded vertices        {}\n", r.weldedVertices);
  fmt::print("unique edges           {}\n", r.uniqueEdges);
  fmt::print("edges with 1/2/>2 tri  {} / {} / {}\n", r.boundaryEdges, r.manifoldEdges, r.nonManifoldEdges);
  fmt::print("degenerate triangles   {}\n", r.degenerateTriangles);
  fmt::print("same-winding edges     {}\n", r.sameWindingEdges);
  fmt::print("max opposite vertices  {}\n", r.maxOppositeVertices);
  fmt::print("edge instances (<= {})  {}\n", o.maxOpposite, r.edgeInstances);
  fmt::print("bounds                 ({}, {}, {}) .. ({}, {}, {})\n", r.bounds.min.x, r.bounds.min.y, r.bounds.min.z,
             r.bounds.max.x, r.bounds.max.y, r.bounds.max.z);
  fmt::print("float steps            {} at the largest coordinate {}; shortest edge {}\n", precision.spacing,
             precision.largestCoordinate, precision.shortestEdge);
  fmt::print("time                   load {:.1f} ms, adjacency {:.1f} ms\n", loadMs, adjacencyMs);
  if (!o.closedParts) return;
  fmt::print("closed parts           {} of {} eligible, {} triangles ({:.1f} ms)\n", closed.eligibleParts, closed.parts,
             closed.eligibleTriangles, closed.analysisMs);
  for (const auto& [reason, count] : closed.notEligible) fmt::print("  not eligible: {:<14} {}\n", reason, count);
  for (const auto& l : closed.lights)
    fmt::print("light ({}, {}, {}, {})  drops {} triangles; parts keeping light-facing {}, facing away {}, all {}\n",
               l.light.x, l.light.y, l.light.z, l.light.w, l.dropped, l.lightFacing, l.facingAway, l.all);
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Topology of a scene: triangles, welded vertices, edges by triangle count");
  cmd->add_option("scene", options->scene, "Scene file or procedural spec (spheres:NxM, cube-edge, default, ...)")
      ->required();
  addImportOptions(*cmd, options->import);
  addGroundOption(*cmd, options->view.ground);
  addLightOption(*cmd, options->view);
  cmd->add_option("--max-opposite", options->maxOpposite, "Split edges into instances of at most N opposite vertices")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->add_flag("--closed-parts", options->closedParts,
                "Also the closed parts whose back faces are proven redundant, and what each light drops of them");
  cmd->callback([options] { runInfo(*options); });
}

}  // namespace sombra::cli

#include <fmt/core.h>

#include "commands.hpp"
#include "options.hpp"
#include "sombra/scene/ground.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/topology/analyze.hpp"
#include "sombra/topology/precision.hpp"
#include "sombra/util/timer.hpp"

namespace sombra::cli {
namespace {

struct InfoOptions {
  std::string scene;
  ImportOptions import;
  uint32_t maxOpposite = 2;
  bool json = false;
  bool ground = false;
};

void runInfo(const InfoOptions& o) {
  Timer timer;
  Scene scene = loadScene(o.scene, o.import);
  if (o.ground) addGroundUnder(scene);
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

  if (o.json) {
    const nlohmann::json j = {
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
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Topology of a scene: triangles, welded vertices, edges by triangle count");
  cmd->add_option("scene", options->scene, "Scene file or procedural spec (spheres:NxM, cube-edge, default, ...)")
      ->required();
  addImportOptions(*cmd, options->import);
  addGroundOption(*cmd, options->ground);
  cmd->add_option("--max-opposite", options->maxOpposite, "Split edges into instances of at most N opposite vertices")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->callback([options] { runInfo(*options); });
}

}  // namespace sombra::cli

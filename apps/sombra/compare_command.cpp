// sombra compare: several methods on one view, each mask checked pixel by pixel against the exact
// CPU reference traced from that method's own G-buffer (thesis Fig. 4.10's difference images) and
// scored by lit and dark coverage (Sec. 4.6, Eq. 4.5).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "method_runner.hpp"
#include "method_score.hpp"
#include "options.hpp"
#include "sombra/image/coverage_score.hpp"
#include "sombra/image/image.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"

namespace sombra::cli {
namespace {

struct CompareOptions {
  std::string scene;
  ImportOptions import;
  std::string methods;
  std::string size = "640x360";
  std::string out = "out/compare";
  MethodSettings settings;
  ViewOptions view;
};

void runCompare(const CompareOptions& o) {
  const std::vector<std::string> methods = parseMethodList(o.methods.empty() ? fmt::format("{}", fmt::join(allMethodNames(), ",")) : o.methods);
  MethodRunner runner(o.settings, methods);
  uint32_t width = 0, height = 0;
  parseSize(o.size, width, height);
  createOutputDirectory(o.out);
  const std::filesystem::path dir(o.out);
  Scene scene = loadScene(o.scene, o.import);
  applyView(o.view, scene);
  const EmbreeScene embree(scene);

  nlohmann::json results = nlohmann::json::object();
  fmt::print("{:<26} {:>9} {:>9} {:>8} {:>8} {:>8} {:>9} {:>9} {:>8} {:>8}\n", "method", "surface", "compared",
             "differ", "missing", "extra", "boundary", "elsewhere", "lit", "dark");
  bool allExact = true;
  for (const std::string& method : methods) {
    const MethodRendering r = runner.render(method, scene, width, height);
    const MethodScore score = scoreMethod(embree, scene, r, width, height);
    const ReferenceComparison& c = score.comparison;
    const MaskComparison& m = c.mask;
    const std::vector<uint8_t>& compared = score.compared;
    const CoverageScores& scores = score.coverage;
    const std::filesystem::path methodDir = dir / method;
    createOutputDirectory(methodDir.string());
    writePng((methodDir / "mask.png").string(), maskImage(width, height, r.mask));
    writePng((methodDir / "shaded.png").string(), r.shaded);
    writePng((methodDir / "difference.png").string(), maskDifferenceImage(width, height, c.reference, compared));
    const uint64_t elsewhere = c.elsewhere.size();
    const bool precise = gpu::findMethod(method).precise;
    allExact = allExact && (elsewhere == 0 || !precise);
    results[method] = {{"surface_pixels", c.surfacePixels},
                       {"compared_pixels", c.comparedPixels},
                       {"differing", m.differing},
                       {"missing_shadow", m.missingShadow},
                       {"extra_shadow", m.extraShadow},
                       {"differing_near_boundary", m.differingNearBoundary},
                       {"differing_boundary_in_pixel", c.differingBoundaryInPixel},
                       {"differing_elsewhere", elsewhere},
                       {"differing_fraction", double(m.differing) / double(m.pixels)},
                       {"precise", precise},
                       {"lit_coverage", scores.lit},
                       {"dark_coverage", scores.dark},
                       {"mask_checksum", fmt::format("{:016x}", maskChecksum(r.mask))},
                       {"time_ms", r.timeMs},
                       {"memory_bytes", r.memoryBytes}};
    fmt::print("{:<26} {:>9} {:>9} {:>8} {:>8} {:>8} {:>9} {:>9} {:>8.4f} {:>8.4f}\n", method, c.surfacePixels,
               c.comparedPixels, m.differing, m.missingShadow, m.extraShadow,
               m.differingNearBoundary + c.differingBoundaryInPixel, elsewhere, scores.lit, scores.dark);
  }
  nlohmann::json report = viewJson(scene);
  report.update({{"scene", scene.name},
                 {"size", {width, height}},
                 {"zpass", o.settings.zPass},
                 {"volume_counter", o.settings.values.at(gpu::MethodOption::VolumeCounter)},
                 {"device", runner.deviceName()},
                 {"reference", "rt-cpu traced from each method's own G-buffer"},
                 {"methods", results}});
  writeText((dir / "compare.json").string(), report.dump(2) + "\n");
  fmt::print("{} -> {} (difference.png: red missing shadow, green extra shadow; lit/dark: Eq. 4.5 coverage)\n",
             allExact ? "all precise masks exact away from shadow boundaries"
                      : "some precise masks differ away from shadow boundaries",
             dir.string());
}

}  // namespace

void addCompareCommand(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Masks of several methods against the exact reference: per method mask.png, shaded.png, "
                 "difference.png, and compare.json with the counts");
  cmd->add_option("scene", options->scene, "Scene file or procedural spec")->required();
  addImportOptions(*cmd, options->import);
  cmd->add_option("--methods", options->methods,
                  fmt::format("Comma-separated methods (default: all of {})", fmt::join(allMethodNames(), ", ")));
  cmd->add_option("--size", options->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--out", options->out, "Output directory, created if missing")->capture_default_str();
  addMethodOptions(*cmd, options->settings);
  addLightOption(*cmd, options->view);
  addGroundOption(*cmd, options->view.ground);
  addCameraOptions(*cmd, options->view);
  cmd->callback([options] { runCompare(*options); });
}

}  // namespace sombra::cli

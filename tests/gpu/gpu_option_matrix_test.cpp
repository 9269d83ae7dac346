// Every Vulkan method with its defaults and with each non-default value of every option it takes,
// one option at a time, on two small scenes: the digests of what each case renders (G-buffer,
// masks, shaded image) and of what it set up (the owners' bytes, the stages timed) must equal the
// ones recorded in option_matrix_<scene>.txt beside this file. A refactoring of the options, the
// registry or the methods' plumbing that changes no behaviour keeps them; a changed default, a
// choice read wrong or a value that no longer reaches its method changes one.
//
// The digests are the driver's: on another driver than the one that recorded them the test is
// skipped. After a change that is meant to change what a method renders, record them again:
//   SOMBRA_OPTION_MATRIX_WRITE=1 build/bin/gpu_option_matrix_test
// which rewrites tests/gpu/option_matrix_*.txt (commit them with the change, saying why).
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/fnv_hash.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 48;
constexpr uint32_t kHeight = 32;

// A non-default value of each option that takes a free value (the others take each of their
// choices). A new option of that kind needs one here.
const std::map<std::string, std::string>& freeValues() {
  static const std::map<std::string, std::string> values = {
      {"--sm-size", "256"},          {"--depth-bias", "4"},       {"--slope-bias", "0.5"},
      {"--normal-offset", "0.25"},   {"--spot-direction", "0.2,-1,0.1"},
      {"--spot-fov", "60"},          {"--memory-budget", "1024"}, {"--dpm-size", "64"},
      {"--ofts-size", "64"},         {"--ofts-heat-size", "32"},  {"--ofts-reprojection-threshold", "1"},
  };
  return values;
}

struct MatrixScene {
  std::string label;
  Scene scene;
  gpu::FrameView view;
};

// The default scene with its light and a second point light (two masks per frame), and the
// closed box under a directional light.
MatrixScene matrixScene(const std::string& label) {
  MatrixScene s{label, loadScene(label), {}};
  s.view.camera = s.scene.camera;
  s.view.lights = {s.scene.light};
  if (label == "default") s.view.lights.push_back({-3.0f, 6.0f, 4.0f, 1.0f});
  if (label == "box") s.view.lights = {glm::vec4(0.3f, 1.0f, 0.45f, 0.0f)};
  return s;
}

// "<method>" for the defaults, "<method> --flag value ..." for the options set.
struct Case {
  std::string method;
  std::vector<std::pair<std::string, std::string>> values;  // flag, value
  std::string name() const {
    std::string n = method;
    for (const auto& [flag, value] : values) n += fmt::format(" {} {}", flag, value);
    return n;
  }
};

// Choices that only work together with a non-default value of another option: cpusv's naive and
// robust3 algorithms have the scalar kernel alone; hssv's ID encoding is the octree's, which its
// default hierarchy does not take for the matrix scenes' lights (outside the box, directional);
// ofts' rectangles are reprojection's.
const std::vector<Case>& combinedCases() {
  static const std::vector<Case> cases = {
      {"cpusv", {{"--algorithm", "naive"}, {"--kernel", "scalar"}}},
      {"cpusv", {{"--algorithm", "robust3"}, {"--kernel", "scalar"}}},
      {"hssv", {{"--hssv-hierarchy", "octree"}, {"--hssv-ids", "expanded"}}},
      {"ofts", {{"--ofts-reprojection-threshold", "1"}, {"--ofts-reprojection-rectangles", "4"}}},
  };
  return cases;
}

std::vector<Case> matrixCases() {
  std::vector<Case> cases;
  for (const gpu::MethodTraits& traits : gpu::methodTraits()) {
    if (!traits.onDevice) continue;
    cases.push_back({traits.name, {}});
    for (const gpu::MethodOption option : traits.options) {
      const gpu::OptionSchema& schema = gpu::optionSchema(option);
      std::vector<std::string> values;
      for (const std::string& choice : schema.choices)
        if (choice != schema.defaultValue) values.push_back(choice);
      if (schema.choices.empty()) {
        const auto value = freeValues().find(schema.flag);
        if (value == freeValues().end()) ADD_FAILURE() << "no value to try for " << schema.flag << " in freeValues()";
        else values.push_back(value->second);
      }
      for (const std::string& value : values) cases.push_back({traits.name, {{schema.flag, value}}});
    }
  }
  cases.insert(cases.end(), combinedCases().begin(), combinedCases().end());
  return cases;
}

uint64_t imageDigest(const gpu::Rendering& r) {
  Fnv1a64 hash;
  hash.add(r.gbuffer.position.data(), r.gbuffer.position.size() * sizeof(glm::vec3));
  hash.add(r.gbuffer.normal.data(), r.gbuffer.normal.size() * sizeof(glm::vec3));
  hash.add(r.gbuffer.triangle.data(), r.gbuffer.triangle.size() * sizeof(uint32_t));
  for (const std::vector<uint8_t>& mask : r.masks) hash.add(mask.data(), mask.size());
  hash.add(r.shaded.pixels.data(), r.shaded.pixels.size());
  return hash.value();
}

uint64_t setupDigest(const gpu::Rendering& r) {
  Fnv1a64 hash;
  for (const auto& [owner, bytes] : r.memoryBytes) {
    hash.add(owner.data(), owner.size());
    hash.addValue(bytes);
  }
  for (const auto& [stage, ms] : r.stageMs) hash.add(stage.data(), stage.size());
  return hash.value();
}

// One line per case: "<scene> | <case> | <image digest> <setup digest>", or the kind of error
// the case stops with in place of the digests.
std::string runCase(gpu::Renderer& renderer, const MatrixScene& s, const Case& c) {
  gpu::MethodOptions options;
  options.method = gpu::parseMethod(c.method);
  options.warmupFrames = 0;
  options.measuredFrames = 1;
  std::string outcome;
  try {
    for (const auto& [flag, value] : c.values)
      for (const gpu::OptionSchema& schema : gpu::methodOptionSchemas())
        if (schema.flag == flag) gpu::setOptionValue(options, schema.option, value);
    const gpu::Rendering r = renderer.render(s.scene, kWidth, kHeight, options, s.view);
    outcome = fmt::format("{:016x} {:016x}", imageDigest(r), setupDigest(r));
  } catch (const UnsupportedError&) {
    outcome = "unsupported";
  } catch (const InputError&) {
    outcome = "input error";
  } catch (const std::invalid_argument&) {
    outcome = "invalid argument";
  }
  return fmt::format("{} | {} | {}", s.label, c.name(), outcome);
}

// The recorded digests of one scene: a "driver: ..." line, then one line per case.
struct Recorded {
  std::string driver;
  std::map<std::string, std::string> lines;  // "<scene> | <case>" -> the whole line
};

std::string digestFile(const std::string& label) {
  return fmt::format("{}/gpu/option_matrix_{}.txt", SOMBRA_TESTS_DIR, label);
}

std::string caseKey(const std::string& line) { return line.substr(0, line.rfind(" | ")); }

Recorded readRecorded(const std::string& path) {
  Recorded recorded;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    if (line.rfind("driver: ", 0) == 0) recorded.driver = line.substr(8);
    else if (!line.empty() && line[0] != '#') recorded.lines[caseKey(line)] = line;
  }
  return recorded;
}

// Renders every case of scene `label` and compares the lines with the recorded ones, or, with
// SOMBRA_OPTION_MATRIX_WRITE set, records them.
void checkScene(const std::string& label) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string path = digestFile(label);
  const bool write = std::getenv("SOMBRA_OPTION_MATRIX_WRITE") != nullptr;
  const Recorded recorded = readRecorded(path);
  if (!write) {
    ASSERT_FALSE(recorded.lines.empty()) << "no digests in " << path;
    if (recorded.driver != renderer.driverName())
      GTEST_SKIP() << "digests recorded on " << recorded.driver << ", this driver is " << renderer.driverName();
  }
  const MatrixScene s = matrixScene(label);
  std::vector<std::string> lines;
  for (const Case& c : matrixCases()) lines.push_back(runCase(renderer, s, c));
  test::expectNoValidationErrors(renderer);
  if (write) {
    std::ofstream file(path);
    file << "# gpu_option_matrix_test's digests of scene " << label << " (see the test's header)\n";
    file << "driver: " << renderer.driverName() << "\n";
    for (const std::string& line : lines) file << line << "\n";
    ASSERT_TRUE(file.flush()) << "cannot write " << path;
    return;
  }
  size_t checked = 0;
  for (const std::string& line : lines) {
    const auto expected = recorded.lines.find(caseKey(line));
    if (expected == recorded.lines.end()) {
      ADD_FAILURE() << "not recorded: " << line;
      continue;
    }
    EXPECT_EQ(line, expected->second);
    ++checked;
  }
  EXPECT_EQ(checked, recorded.lines.size()) << "recorded cases that no longer exist";
}

TEST(OptionMatrix, DefaultSceneWithTwoLightsRendersAsRecorded) { checkScene("default"); }
TEST(OptionMatrix, BoxUnderADirectionalLightRendersAsRecorded) { checkScene("box"); }

}  // namespace
}  // namespace sombra

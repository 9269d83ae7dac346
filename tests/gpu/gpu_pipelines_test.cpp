// Pipelines: every one is made while a method is set up, none while a frame renders (each method,
// the stencil methods' float counter on stack:256 and HSSV's octree path for a light inside the
// scene included); the pipeline cache file is written when a renderer goes, read by the next on
// the same cache directory, and a corrupt or foreign file is ignored with a warning naming it.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <vulkan/vulkan_core.h>

#include "gpu_test_renderer.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/fnv_hash.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64, kHeight = 48;

// A light inside the scene's box, a little way into it from a corner of its top: HSSV's octree
// path instead of its fallback.
glm::vec4 lightInside(const Scene& scene) {
  const Bounds box = scene.bounds();
  return glm::vec4(box.min + (box.max - box.min) * glm::vec3(0.37f, 0.83f, 0.41f), 1.0f);
}

// Renders the first frames of `options` on `scene` and expects that they make no pipeline.
void expectFramesMakeNoPipeline(gpu::Renderer& renderer, const Scene& scene, const gpu::MethodOptions& options,
                                const std::vector<gpu::FrameView>& frames) {
  SCOPED_TRACE(gpu::methodName(options.method) + " " + gpu::optionValue(options, gpu::MethodOption::Counting));
  gpu::Session session = renderer.open(scene, kWidth, kHeight, options);
  const uint64_t madeAtSetUp = renderer.deviceStatistics().pipelinesCreated;
  for (const gpu::FrameView& view : frames) session.render(view);
  EXPECT_EQ(renderer.deviceStatistics().pipelinesCreated, madeAtSetUp);
}

TEST(GpuPipelines, FramesMakeNoPipeline) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  const std::vector<gpu::FrameView> frames = {{scene.camera, {scene.light}}, {scene.camera, {lightInside(scene)}}};
  uint32_t methods = 0;
  for (const gpu::MethodTraits& method : gpu::methodTraits()) {
    if (!method.onDevice || !renderer.missingFeatures(method).empty()) continue;
    ++methods;
    gpu::MethodOptions options;
    options.method = method.method;
    for (const char* counting : {"zfail", "zpass", "auto"}) {
      if (method.stencil()) gpu::setOptionValue(options, gpu::MethodOption::Counting, counting);
      expectFramesMakeNoPipeline(renderer, scene, options, frames);
      if (!method.stencil()) break;
    }
  }
  EXPECT_GT(methods, 10u);
  std::printf("%u methods\n", methods);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuPipelines, FloatCounterFramesMakeNoPipeline) {
  // More overlapping volumes than the stencil counts: the automatic counter takes the float one.
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("stack:256");
  for (const gpu::MethodTraits& method : gpu::methodTraits()) {
    if (!method.onDevice || !method.stencil() || !renderer.missingFeatures(method).empty()) continue;
    for (const char* counting : {"zfail", "zpass", "auto"}) {
      gpu::MethodOptions options;
      options.method = method.method;
      gpu::setOptionValue(options, gpu::MethodOption::Counting, counting);
      expectFramesMakeNoPipeline(renderer, scene, options, {{scene.camera, {scene.light}}});
    }
  }
  test::expectNoValidationErrors(renderer);
}

// Each test gets a cache directory of its own; warnings go to `log` while it lives.
class PipelineCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("sombra-pipeline-cache-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory_);
    setenv("XDG_CACHE_HOME", directory_.c_str(), 1);
    unsetenv("SOMBRA_PIPELINE_CACHE");
    previous_ = spdlog::default_logger();
    spdlog::set_default_logger(
        std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_mt>(log)));
  }
  void TearDown() override {
    spdlog::set_default_logger(previous_);
    std::filesystem::remove_all(directory_);
  }

  struct Run {
    gpu::DeviceStatistics before;  // once the renderer is made
    gpu::DeviceStatistics after;   // once it has rendered
    std::vector<uint8_t> mask;
  };

  // A validated renderer rendering cssv on the default scene, then destroyed (writing the cache).
  static Run render() {
    setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
    gpu::Renderer renderer(gpu::DeviceOptions{"", true, {}});
    Run run;
    run.before = renderer.deviceStatistics();
    run.mask = renderer.render(loadScene("default"), kWidth, kHeight, test::singleFrame("cssv")).masks.front();
    run.after = renderer.deviceStatistics();
    test::expectNoValidationErrors(renderer);
    return run;
  }

  std::filesystem::path file() const {
    for (const auto& entry : std::filesystem::directory_iterator(directory_ / "sombra"))
      if (entry.path().extension() == ".bin") return entry.path();
    return {};
  }

  std::vector<char> readFile() const {
    std::ifstream in(file(), std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  }

  void writeFile(const std::vector<char>& bytes) const {
    std::ofstream(file(), std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  }

  std::filesystem::path directory_;
  std::ostringstream log;

 private:
  std::shared_ptr<spdlog::logger> previous_;
};

TEST_F(PipelineCacheTest, SecondRendererLoadsTheFirstsCache) {
  const Run first = render();
  EXPECT_FALSE(first.before.pipelineCacheLoaded);
  EXPECT_EQ(std::filesystem::path(first.before.pipelineCacheFile).parent_path(), directory_ / "sombra");
  ASSERT_TRUE(std::filesystem::exists(first.before.pipelineCacheFile)) << "written when the renderer went";
  // sombra's header and at least the Vulkan one (lavapipe's cache holds nothing more).
  EXPECT_GE(std::filesystem::file_size(first.before.pipelineCacheFile), 32u + sizeof(VkPipelineCacheHeaderVersionOne));
  const uint64_t made = first.after.pipelinesCreated - first.before.pipelinesCreated;
  EXPECT_GT(made, 0u);

  const Run second = render();
  EXPECT_TRUE(second.before.pipelineCacheLoaded);
  EXPECT_EQ(second.after.pipelinesCreated - second.before.pipelinesCreated, made);
  // Where the driver reports cache hits, the second renderer's pipelines came from the file.
  if (second.after.pipelineCacheHits > 0) {
    EXPECT_GT(second.after.pipelineCacheHits, first.after.pipelineCacheHits);
  }
  std::printf("pipelines %llu, cache hits %llu then %llu\n", (unsigned long long)made,
              (unsigned long long)first.after.pipelineCacheHits, (unsigned long long)second.after.pipelineCacheHits);
  EXPECT_EQ(second.mask, first.mask);
  EXPECT_EQ(log.str(), "");
}

// The cache file with the pipelineCacheUUID of its data changed and its checksum made to match:
// a well-formed file of another driver.
std::vector<char> foreignDriver(std::vector<char> bytes) {
  constexpr size_t kData = 32;  // after sombra's header
  bytes[kData + offsetof(VkPipelineCacheHeaderVersionOne, pipelineCacheUUID)] ^= 0x5a;
  Fnv1a64 hash;
  hash.add(bytes.data() + kData, bytes.size() - kData);
  const uint64_t checksum = hash.value();
  std::memcpy(bytes.data() + 24, &checksum, sizeof checksum);
  return bytes;
}

TEST_F(PipelineCacheTest, CorruptOrForeignFilesAreIgnoredWithAWarning) {
  const Run valid = render();
  const std::vector<char> good = readFile();
  ASSERT_GE(good.size(), 32u + sizeof(VkPipelineCacheHeaderVersionOne));
  struct Case {
    const char* name;
    std::vector<char> bytes;
    const char* problem;  // in the warning
  };
  std::vector<char> flipped = good;
  flipped[flipped.size() / 2] ^= 0x01;
  const std::vector<Case> cases = {
      {"flipped data byte", flipped, "checksum mismatch"},
      {"truncated", std::vector<char>(good.begin(), good.begin() + std::ptrdiff_t(good.size() / 2)), "bytes where"},
      {"another driver", foreignDriver(good), "pipelineCacheUUID differs"},
      {"not a cache", std::vector<char>(100, 'x'), "not a sombra pipeline cache"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    writeFile(c.bytes);
    log.str("");
    const Run run = render();
    EXPECT_FALSE(run.before.pipelineCacheLoaded);
    const std::string warning = log.str();
    EXPECT_NE(warning.find(file().string()), std::string::npos) << warning;
    EXPECT_NE(warning.find(c.problem), std::string::npos) << warning;
    EXPECT_EQ(run.mask, valid.mask);
    // The renderer wrote a valid file back: the next one loads it without a word.
    log.str("");
    const Run next = render();
    EXPECT_TRUE(next.before.pipelineCacheLoaded);
    EXPECT_EQ(log.str(), "");
  }
}

TEST_F(PipelineCacheTest, OffKeepsItInMemory) {
  setenv("SOMBRA_PIPELINE_CACHE", "off", 1);
  const Run run = render();
  EXPECT_EQ(run.before.pipelineCacheFile, "");
  EXPECT_FALSE(run.before.pipelineCacheLoaded);
  EXPECT_FALSE(std::filesystem::exists(directory_ / "sombra"));
}

}  // namespace
}  // namespace sombra

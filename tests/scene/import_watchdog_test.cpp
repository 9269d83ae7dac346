// The watchdog around Assimp: a hanging or crashing import becomes an InputError naming the file
// and the importer within the timeout; a scene comes back from the child process intact. And the
// regression corpus: every input that ever hung or crashed an importer now ends within the timeout.
#include "sombra/scene/import_watchdog.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include "scene/scene_test_support.hpp"
#include "sombra/scene/import.hpp"
#include "sombra/scene/validate.hpp"

namespace sombra {
namespace {

using test::expectContains;
using test::inputErrorMessage;

double secondsOf(const std::function<void()>& action) {
  const auto start = std::chrono::steady_clock::now();
  action();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(ImportWatchdog, StopsAnImporterThatNeverReturns) {
  std::string message;
  const double seconds = secondsOf([&] {
    message = inputErrorMessage([] {
      importWithWatchdog("stuck.dae", "Assimp's Test Importer", 0.5, []() -> Scene {
        while (true) pause();
      });
    });
  });
  expectContains(message, "stuck.dae: Assimp's Test Importer did not return within 0.5 s");
  EXPECT_LT(seconds, 10.0);  // not a speed test: only that the wait ended, with room for a loaded machine
}

TEST(ImportWatchdog, TurnsACrashIntoAnError) {
  const std::string message = inputErrorMessage([] {
    // abort(), as a failed assertion inside Assimp would; the sanitizers leave SIGABRT alone.
    importWithWatchdog("crash.dae", "Assimp's Test Importer", 30.0, []() -> Scene { std::abort(); });
  });
  expectContains(message, "crash.dae: Assimp's Test Importer crashed (signal 6");
}

TEST(ImportWatchdog, PassesTheChildsInputErrorOn) {
  try {
    importWithWatchdog("bad.dae", "Assimp's Test Importer", 30.0,
                       []() -> Scene { throw InputError("bad.dae", "Assimp could not read it: broken"); });
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "bad.dae: Assimp could not read it: broken");
    EXPECT_EQ(error.source(), "bad.dae");
  }
}

TEST(ImportWatchdog, BringsTheSceneBackBitForBit) {
  Scene sent;
  sent.positions = {{-0.0f, 1e-45f, 3.4e38f}, {1.325265f, 2, 3}, {0, 1, 0}, {5, 5, 5}};
  sent.triangles = {{0, 1, 2}, {1, 2, 3}, {3, 2, 1}};
  sent.meshes = {MeshRange{"first", 0, 2, {0.25f, 0.5f, 0.75f}}, MeshRange{"", 2, 1, {1, 1, 1}}};
  const Scene got = importWithWatchdog("scene.dae", "Assimp's Test Importer", 30.0, [&] { return sent; });
  ASSERT_EQ(got.positions.size(), sent.positions.size());
  EXPECT_EQ(0, std::memcmp(got.positions.data(), sent.positions.data(), sent.positions.size() * sizeof(glm::vec3)));
  EXPECT_EQ(got.triangles, sent.triangles);
  ASSERT_EQ(got.meshes.size(), 2u);
  for (size_t m = 0; m < 2; ++m) {
    EXPECT_EQ(got.meshes[m].name, sent.meshes[m].name);
    EXPECT_EQ(got.meshes[m].firstTriangle, sent.meshes[m].firstTriangle);
    EXPECT_EQ(got.meshes[m].triangleCount, sent.meshes[m].triangleCount);
    EXPECT_EQ(got.meshes[m].baseColor, sent.meshes[m].baseColor);
  }
}

// Assimp 5.2's PLY importer never returns on this file (its header is cut before end_header).
TEST(ImportWatchdog, ForcedAssimpOnTheTruncatedPlyEndsWithAnErrorNamingFileAndImporter) {
  const std::string path = std::string(SOMBRA_REGRESSIONS_DIR) + "/truncated-header.ply";
  const std::string message = inputErrorMessage([&] { importScene(path, {Importer::Assimp, 2.0}); });
  expectContains(message, path + ": ");
  // Assimp's own error is as good, should a later Assimp return on it.
  if (message.find("Assimp could not read it") == std::string::npos)
    expectContains(message, "Assimp's Stanford Polygon Library (PLY) Importer did not return within 2 s");
}

TEST(ImportWatchdog, OwnPlyReaderRefusesTheTruncatedHeader) {
  const std::string path = std::string(SOMBRA_REGRESSIONS_DIR) + "/truncated-header.ply";
  const std::string message = inputErrorMessage([&] { importScene(path); });
  expectContains(message, path + ": line 3 of the PLY header: the file ends (at byte 57) before end_header");
}

// Every file of the corpus, through the automatic choice and (OBJ, PLY, STL) through Assimp too:
// a valid scene or an InputError, within the timeout. The corpus holds the Collada files that
// hung Assimp in the fuzz test.
TEST(RegressionCorpus, EveryFileEndsWithASceneOrAnError) {
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SOMBRA_REGRESSIONS_DIR)) {
    ++files;
    const std::string path = entry.path().string();
    const std::string extension = entry.path().extension().string();
    const bool own = extension == ".obj" || extension == ".ply" || extension == ".stl";
    for (const Importer importer : {Importer::Automatic, Importer::Assimp}) {
      if (importer == Importer::Assimp && !own) continue;
      const auto start = std::chrono::steady_clock::now();
      try {
        validateScene(importScene(path, {importer, 1.0}));
      } catch (const InputError& error) {
        expectContains(error.what(), path + ": ");
      }
      EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10)) << path;
    }
  }
  EXPECT_GE(files, 4u);
}

}  // namespace
}  // namespace sombra

#include "sombra/scene/load.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/scene_test_support.hpp"
#include "sombra/scene/procedural.hpp"

namespace sombra {
namespace {

using test::expectContains;
using test::inputErrorMessage;
using test::TempDir;

TEST(LoadScene, BuildsProceduralSpecs) {
  const Scene scene = loadScene("spheres:2x2:segments=8");
  EXPECT_EQ(scene.name, "spheres:2x2:segments=8");
  EXPECT_EQ(scene.triangles.size(), 4u * 8 * 6 + 2);
}

TEST(LoadScene, ImportsFiles) {
  const TempDir dir;
  const std::string path = dir.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const Scene scene = loadScene(path);
  EXPECT_EQ(scene.name, path);
  EXPECT_EQ(scene.triangles.size(), 2u);
}

TEST(LoadScene, ImportsTheTeapot) {
  const std::string path = std::string(SOMBRA_SCENES_DIR) + "/utah-teapot/teapot.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  EXPECT_EQ(loadScene(path).triangles.size(), 992u);
}

TEST(LoadScene, NamesMissingFilesAndTheProceduralAlternatives) {
  for (const std::string spec : {"cubes:3", "/nonexistent/scene.obj"}) {
    const std::string message = inputErrorMessage([&] { loadScene(spec); });
    expectContains(message, spec + ": ");
    expectContains(message, "no such file");
    // Every procedural scene, as procedural.hpp spells it.
    for (const char* form : {"spheres:NxM[:segments=S]", "random-spheres:N[:segments=S]", "hairball:N", "stack:N",
                             "cube-edge", "box", "default"})
      expectContains(message, form);
  }
}

TEST(LoadScene, ReportsBadProceduralSpecs) {
  const std::string message = inputErrorMessage([&] { loadScene("spheres:0x3"); });
  expectContains(message, "spheres:0x3: ");
  expectContains(message, "at least 1");
}

TEST(LoadScene, ReportsImportErrors) {
  const TempDir dir;
  const std::string path = dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 -nan 0\nf 1 2 3\n");
  const std::string message = inputErrorMessage([&] { loadScene(path); });
  expectContains(message, path);
  expectContains(message, "not finite");
}

}  // namespace
}  // namespace sombra

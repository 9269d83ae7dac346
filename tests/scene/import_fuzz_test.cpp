// Deterministic mutation fuzzing of scene loading: small seed files of every format (OBJ, PLY
// ASCII and binary, STL ASCII and binary, glTF, Collada, the start of the Utah teapot, the
// regression corpus) are mutated by a seeded generator (bit flips, byte changes, truncation,
// insertion of bytes and troublesome tokens, deletion, duplication, splicing) and loaded. Every
// case must give a valid scene or an InputError naming the file: no crash, no hang (Assimp's
// formats run under the watchdog, so its hangs become errors), no sanitizer report under ASan.
// SOMBRA_FUZZ_CASES=N runs N cases per seed instead of the default (for longer campaigns);
// SOMBRA_FUZZ_KEEP=DIR copies every input that hit the watchdog or crashed Assimp into DIR, to
// be added to tests/scene/regressions.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "missing_scenes.hpp"
#include "scene/mesh_writers.hpp"
#include "scene/scene_test_support.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

using test::TempDir;

struct Seed {
  std::string name;       // for messages
  std::string extension;  // decides the reader
  std::string bytes;
};

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const char* const kCollada = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_geometries><geometry id="tri" name="tri"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 1 0 0 1 1 0 0 1 0</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <polylist count="1"><input semantic="VERTEX" source="#v" offset="0"/><vcount>4</vcount><p>0 1 2 3</p></polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node name="n"><matrix>1 0 0 2 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
    <instance_geometry url="#tri"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

// The glTF's buffer is a data URI, so that the case is one file: the quad 0 1 2 / 0 2 3.
const char* const kGltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"name": "n", "translation": [1, 0, 0], "mesh": 0}],
 "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "buffers": [{"byteLength": 60, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAgD8AAAAAAAABAAIAAAACAAMA"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]}
)";

// The teapot's first 40 vertices and the faces among them.
std::string teapotStart() {
  const std::string teapot = readFile(std::string(SOMBRA_SCENES_DIR) + "/utah-teapot/teapot.obj");
  std::istringstream lines(teapot);
  std::string line, vertices, faces;
  int count = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("v ", 0) == 0 && count < 40) {
      vertices += line + "\n";
      ++count;
    } else if (line.rfind("f ", 0) == 0) {
      std::istringstream corners(line.substr(2));
      bool inside = true;
      for (int index = 0; corners >> index;) inside = inside && index <= 40;
      if (inside) faces += line + "\n";
    }
  }
  return vertices + faces;
}

bool readBySombra(const std::string& extension) {
  return extension == ".obj" || extension == ".ply" || extension == ".stl";
}

// The seeds; the teapot's, from ../shared/scenes, is noted in `missing` where absent.
std::vector<Seed> seeds(test::MissingScenes& missing) {
  const test::TestMesh cube{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                            {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4}, {2, 3, 7}, {2, 7, 6}}};
  std::vector<Seed> all{
      {"cube.obj", ".obj", test::writeObj(cube, "%.6g")},
      {"groups.obj", ".obj",
       "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\no first\nusemtl a\n"
       "f 1/1/1 2/1/1 3/1/1 4/1/1\ng second group\nusemtl b\nf -4//1 -2//1 -1//1\nf 1 2 3 4 1 3\n"},
      {"ascii.ply", ".ply", test::writePlyAscii(cube, "%.9g")},
      {"little.ply", ".ply", test::writePlyBinary(cube, false)},
      {"big.ply", ".ply", test::writePlyBinary(cube, true)},
      {"layout.ply", ".ply",
       "ply\nformat ascii 1.0\nelement face 1\nproperty uchar flags\nproperty list ushort uint vertex_index\n"
       "element vertex 4\nproperty double z\nproperty short y\nproperty float x\nproperty list uchar float extra\n"
       "end_header\n7 4 0 1 2 3\n0 0 0 0\n0 0 1 1 0.5\n0 1 1 0\n0.5 1 0 2 1 2\n"},
      {"ascii.stl", ".stl", test::writeStlAscii(cube, "%.6g")},
      {"binary.stl", ".stl", test::writeStlBinary(cube)},
      {"quad.gltf", ".gltf", kGltf},
      {"quad.dae", ".dae", kCollada},
  };
  if (missing.present(std::string(SOMBRA_SCENES_DIR) + "/utah-teapot/teapot.obj"))
    all.push_back({"teapot-start.obj", ".obj", teapotStart()});
  // The corpus files that hang Assimp would make most of their mutations wait for the watchdog;
  // import_watchdog_test loads them as they are.
  for (const auto& entry : std::filesystem::directory_iterator(SOMBRA_REGRESSIONS_DIR))
    if (readBySombra(entry.path().extension().string()))
      all.push_back({entry.path().filename().string(), entry.path().extension().string(), readFile(entry.path())});
  return all;
}

class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  std::string mutate(std::string bytes, const std::string& donor) {
    const int steps = 1 + static_cast<int>(below(4));
    for (int s = 0; s < steps; ++s) step(bytes, donor);
    return bytes;
  }

 private:
  uint64_t below(uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  void step(std::string& b, const std::string& donor) {
    static const char* const kTokens[] = {
        "-1",    "nan",          "1e39",     "-0", "4294967295",           "2147483648",
        "0",     "\n",           " ",        "/",  "99999999999999999999", "-inf",
        "1e-50", "end_header\n", "f 1 2 3\n"};
    static const char kBytes[] = {'\0', '\n', '\r', ' ', '-', '9', '.', 'e', '\xff', '\x80', '<', '"'};
    switch (below(8)) {
      case 0:
        if (!b.empty()) b[below(b.size())] ^= static_cast<char>(1u << below(8));
        break;
      case 1:
        if (!b.empty()) b[below(b.size())] = below(2) ? kBytes[below(sizeof(kBytes))] : static_cast<char>(below(256));
        break;
      case 2:
        b.resize(below(b.size() + 1));
        break;
      case 3:
        b.insert(below(b.size() + 1), kTokens[below(std::size(kTokens))]);
        break;
      case 4: {
        std::string random(1 + below(8), '\0');
        for (char& c : random) c = static_cast<char>(below(256));
        b.insert(below(b.size() + 1), random);
        break;
      }
      case 5: {
        const size_t at = below(b.size() + 1);
        b.erase(at, below(16 + 1));
        break;
      }
      case 6: {
        const size_t at = below(b.size() + 1), length = below(std::min<size_t>(b.size() - at, 64) + 1);
        b.insert(below(b.size() + 1), b.substr(at, length));
        break;
      }
      default: {  // splice: this input's head, the donor's tail
        const size_t cut = below(b.size() + 1);
        b = b.substr(0, cut) + donor.substr(below(donor.size() + 1));
        break;
      }
    }
  }

  std::mt19937_64 rng_;
};

uint64_t casesPerSeed(bool assimp) {
  if (const char* text = std::getenv("SOMBRA_FUZZ_CASES")) return std::strtoull(text, nullptr, 10);
  // Assimp's cases fork a child each and are slower; sombra's readers take microseconds.
  return assimp ? 60 : 1000;
}

// The seeds themselves are valid files (the corpus aside), so mutations start from real input.
TEST(ImportFuzz, EverySeedLoads) {
  const TempDir dir;
  size_t checked = 0;
  test::MissingScenes missing;
  for (const Seed& seed : seeds(missing)) {
    if (std::filesystem::exists(std::filesystem::path(SOMBRA_REGRESSIONS_DIR) / seed.name)) continue;
    const Scene scene = loadScene(dir.write(seed.name, seed.bytes), {Importer::Automatic, 30.0});
    EXPECT_GE(scene.triangles.size(), 2u) << seed.name;
    ++checked;
  }
  EXPECT_GE(checked, 10u);
  missing.skipIfAny();
}

TEST(ImportFuzz, EveryMutatedInputLoadsOrFailsWithAnInputError) {
  test::MissingScenes missing;
  const std::vector<Seed> all = seeds(missing);
  const char* keep = std::getenv("SOMBRA_FUZZ_KEEP");
  const TempDir dir;
  uint64_t loaded = 0, refused = 0, stopped = 0;
  for (size_t s = 0; s < all.size(); ++s) {
    const Seed& seed = all[s];
    const bool assimp = !readBySombra(seed.extension);
    const std::string& donor = all[(s + 1) % all.size()].bytes;
    Mutator mutator(0x5eed0000u + s);
    for (uint64_t c = 0; c < casesPerSeed(assimp); ++c) {
      const std::string input = mutator.mutate(seed.bytes, donor);
      // A fresh name per case: truncating a file that was just mapped is slow on some file systems.
      const std::string path = dir.write("case" + std::to_string(c) + seed.extension, input);
      try {
        loadScene(path, {Importer::Automatic, 2.0});
        ++loaded;
      } catch (const InputError& error) {
        const std::string message = error.what();
        ASSERT_EQ(message.rfind(path + ": ", 0), 0u) << seed.name << " case " << c << ": " << message;
        ++refused;
        const bool watchdog = message.find("did not return within") != std::string::npos ||
                              message.find(" crashed (signal") != std::string::npos;
        stopped += watchdog;
        if (watchdog && keep != nullptr)
          std::filesystem::copy_file(
              path, std::filesystem::path(keep) / (seed.name + "." + std::to_string(c) + seed.extension),
              std::filesystem::copy_options::overwrite_existing);
      } catch (const std::exception& error) {
        FAIL() << seed.name << " case " << c << " threw a " << typeid(error).name() << ": " << error.what();
      }
      std::filesystem::remove(path);
    }
  }
  RecordProperty("loaded", std::to_string(loaded));
  RecordProperty("refused", std::to_string(refused));
  RecordProperty("stopped_by_watchdog", std::to_string(stopped));
  // The mutations must leave some inputs readable, or the fuzzing only tests the first check.
  EXPECT_GT(loaded, 0u);
  EXPECT_GT(refused, 0u);
  missing.skipIfAny();
}

}  // namespace
}  // namespace sombra

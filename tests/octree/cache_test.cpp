// Cache files: exact round trip; a corrupted byte, a truncated file, other parameters or other
// geometry are detected, reported and rebuilt, never used.
#include <filesystem>
#include <fstream>

#include "octree/octree_test_support.hpp"
#include "sombra/octree/cache.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

class OctreeCache : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = test::prepare("default");
    params_ = test::parameters(3, 1.0f);
    path_ = (std::filesystem::temp_directory_path() /
             ("sombra_octree_cache_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())))
                .string();
    std::filesystem::remove(path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }

  uint64_t key() const { return octreeKey(scene_.adjacency, scene_.scene.bounds(), params_); }
  Octree build() const { return buildOctree(scene_.adjacency, scene_.scene.bounds(), params_); }
  Octree loadOrBuild(OctreeSource& source) const {
    return loadOrBuildOctree(scene_.adjacency, scene_.scene.bounds(), params_, path_, {}, &source);
  }
  std::vector<char> fileBytes() const {
    std::ifstream f(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
  }
  void writeBytes(const std::vector<char>& bytes) const {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  void expectRejected(const std::string& why) const {
    try {
      readOctreeFile(path_, key());
      ADD_FAILURE() << "a " << why << " file was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path_);
    }
    OctreeSource source = OctreeSource::Cache;
    const Octree rebuilt = loadOrBuild(source);
    EXPECT_EQ(source, OctreeSource::Built) << why;
    EXPECT_EQ(rebuilt.idBytes, build().idBytes);
    EXPECT_NO_THROW(readOctreeFile(path_, key())) << "the rebuilt file is valid again";
  }

  test::PreparedScene scene_;
  OctreeParameters params_;
  std::string path_;
};

TEST_F(OctreeCache, RoundTripIsExact) {
  const Octree built = build();
  writeOctreeFile(path_, built, key());
  const Octree read = readOctreeFile(path_, key());
  EXPECT_EQ(read.nodeFirstGroup, built.nodeFirstGroup);
  EXPECT_EQ(read.idBytes, built.idBytes);
  ASSERT_EQ(read.groups.size(), built.groups.size());
  for (size_t g = 0; g < built.groups.size(); ++g) {
    EXPECT_EQ(read.groups[g].mask, built.groups[g].mask);
    EXPECT_EQ(read.groups[g].multiplicity, built.groups[g].multiplicity);
    EXPECT_EQ(read.groups[g].count, built.groups[g].count);
    EXPECT_EQ(read.groups[g].byteOffset, built.groups[g].byteOffset);
  }
  EXPECT_EQ(read.geometry.rootMin(), built.geometry.rootMin());
  EXPECT_EQ(read.geometry.rootMax(), built.geometry.rootMax());
  EXPECT_EQ(read.instanceCount, built.instanceCount);
  const OctreeExtractor a(built, scene_.adjacency), b(read, scene_.adjacency);
  for (const glm::vec4& light : test::testLights(built, scene_.adjacency, 50, 50, 3))
    EXPECT_TRUE(test::sameSilhouette(a.extract(light), b.extract(light), light));
}

TEST_F(OctreeCache, SecondLoadComesFromTheCache) {
  OctreeSource source = OctreeSource::Cache;
  loadOrBuild(source);
  EXPECT_EQ(source, OctreeSource::Built);
  loadOrBuild(source);
  EXPECT_EQ(source, OctreeSource::Cache);
}

TEST_F(OctreeCache, BuildIsDeterministic) { EXPECT_EQ(build().idBytes, build().idBytes); }

TEST_F(OctreeCache, CorruptedBytesAreDetected) {
  writeOctreeFile(path_, build(), key());
  const std::vector<char> good = fileBytes();
  for (size_t offset : {size_t{0}, size_t{20}, size_t{45}, good.size() / 2, good.size() - 1}) {
    std::vector<char> bad = good;
    bad[offset] = static_cast<char>(bad[offset] ^ 0x10);
    writeBytes(bad);
    expectRejected("corrupted (byte " + std::to_string(offset) + ")");
  }
}

TEST_F(OctreeCache, TruncatedFilesAreDetected) {
  writeOctreeFile(path_, build(), key());
  const std::vector<char> good = fileBytes();
  for (size_t size : {size_t{0}, size_t{10}, size_t{40}, good.size() - 1}) {
    writeBytes(std::vector<char>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(size)));
    expectRejected("truncated (" + std::to_string(size) + " bytes)");
  }
}

TEST_F(OctreeCache, OtherParametersOrGeometryAreDetected) {
  writeOctreeFile(path_, build(), key());
  OctreeParameters deeper = params_;
  deeper.depth = 4;
  OctreeParameters wider = params_;
  wider.scale = 1.5f;
  OctreeParameters basic = params_;
  basic.compression = OctreeCompression::AllSiblings;
  for (const OctreeParameters& other : {deeper, wider, basic})
    EXPECT_THROW(readOctreeFile(path_, octreeKey(scene_.adjacency, scene_.scene.bounds(), other)), InputError);
  const auto cube = test::prepare("cube-edge");
  EXPECT_THROW(readOctreeFile(path_, octreeKey(cube.adjacency, cube.scene.bounds(), params_)), InputError);

  OctreeSource source = OctreeSource::Cache;
  const Octree rebuilt = loadOrBuildOctree(scene_.adjacency, scene_.scene.bounds(), deeper, path_, {}, &source);
  EXPECT_EQ(source, OctreeSource::Built);
  EXPECT_EQ(rebuilt.geometry.depth(), 4u);
}

TEST_F(OctreeCache, OutsideHierarchyRoundTripsAndIsNeverMixedUp) {
  OctreeParameters outside = params_;
  outside.outsideDepth = 2;
  const Octree built = buildOctree(scene_.adjacency, scene_.scene.bounds(), outside);
  const uint64_t outsideKey = octreeKey(scene_.adjacency, scene_.scene.bounds(), outside);
  writeOctreeFile(path_, built, outsideKey);
  const Octree read = readOctreeFile(path_, outsideKey);
  for (uint32_t f = 0; f < 6; ++f) {
    EXPECT_EQ(read.outside.faces[f].nodeFirstGroup, built.outside.faces[f].nodeFirstGroup) << "face " << f;
    EXPECT_EQ(read.outside.faces[f].idBytes, built.outside.faces[f].idBytes) << "face " << f;
    EXPECT_EQ(read.outside.faces[f].groups.size(), built.outside.faces[f].groups.size()) << "face " << f;
  }
  EXPECT_EQ(read.outside.geometry.depth(), 2u);
  const OctreeExtractor a(built, scene_.adjacency), b(read, scene_.adjacency);
  for (const glm::vec4 light : {glm::vec4(40.0f, 1.0f, -3.0f, 1.0f), glm::vec4(-0.2f, -1.0f, 0.4f, 0.0f)}) {
    ASSERT_TRUE(b.coversOutside(light)) << test::describe(light);
    EXPECT_TRUE(test::sameSilhouette(a.extract(light), b.extract(light), light));
  }
  // A file with the outside part is not one without it, nor one with other outside settings.
  EXPECT_THROW(readOctreeFile(path_, key()), InputError);
  OctreeParameters farther = outside;
  farther.outsideFar = 32.0f;
  EXPECT_THROW(readOctreeFile(path_, octreeKey(scene_.adjacency, scene_.scene.bounds(), farther)), InputError);
  // Corruption in the outside part is detected.
  std::vector<char> bytes = fileBytes();
  bytes[bytes.size() - 8] = static_cast<char>(bytes[bytes.size() - 8] ^ 0x01);
  writeBytes(bytes);
  EXPECT_THROW(readOctreeFile(path_, outsideKey), InputError);
  // The file without the outside part is rebuilt when it is asked for, and the other way round.
  writeOctreeFile(path_, build(), key());
  OctreeSource source = OctreeSource::Cache;
  const Octree rebuilt = loadOrBuildOctree(scene_.adjacency, scene_.scene.bounds(), outside, path_, {}, &source);
  EXPECT_EQ(source, OctreeSource::Built);
  EXPECT_EQ(rebuilt.outside.faces[3].idBytes, built.outside.faces[3].idBytes);
  loadOrBuild(source);
  EXPECT_EQ(source, OctreeSource::Built);
}

TEST_F(OctreeCache, MissingFileIsAnInputError) { EXPECT_THROW(readOctreeFile(path_, key()), InputError); }

}  // namespace
}  // namespace sombra

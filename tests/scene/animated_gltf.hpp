#pragma once
// A small animated glTF for the tests, its buffer embedded as base64: node "spinner" (a rotation
// channel about +y: identity at 1 s, 90 degrees at 3 s) holds node "box" (a unit cube centred on
// the origin, static translation (5, 5, 5) that its translation channel replaces: (1, 0, 0) at
// 0 s, (1, 2, 0) at 1 s, (1, 2, 4) at 2 s); node "floor" (a quad 8 x 8 at y = -1) is still.
// So box vertex v sits at R_y(45 deg * clamp(t - 1, 0, 2)) * (v + T(t)), exactly v + T(t) for
// t <= 1.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sombra::test {

struct AnimatedGltf {
  int translationNode = 1;        // the node the translation channel targets (box; 3 and up: none)
  float translationKey1Y = 2.0f;  // NaN makes a bad key
};

// The cube's 8 corners (+-0.5) in the file's order.
inline std::vector<glm::vec3> animatedBoxCorners() {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
  return corners;
}

inline std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0u);
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

// Writes the glTF to `path` and returns it.
inline std::string writeAnimatedGltf(const std::string& path, const AnimatedGltf& options = {}) {
  std::vector<uint8_t> buffer;
  auto put = [&](const auto& values) {
    const size_t offset = buffer.size();
    buffer.resize(offset + sizeof(values[0]) * values.size());
    std::memcpy(buffer.data() + offset, values.data(), sizeof(values[0]) * values.size());
    while (buffer.size() % 4 != 0) buffer.push_back(0);
    return offset;
  };
  std::vector<float> corners;
  for (const glm::vec3& c : animatedBoxCorners()) corners.insert(corners.end(), {c.x, c.y, c.z});
  // Two triangles per face, counter-clockwise seen from outside.
  const std::vector<uint16_t> cube = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                      2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  const std::vector<float> floor = {-4, -1, -4, 4, -1, -4, 4, -1, 4, -4, -1, 4};
  const std::vector<uint16_t> quad = {0, 2, 1, 0, 3, 2};
  const std::vector<float> translationTimes = {0, 1, 2};
  const std::vector<float> translations = {1, 0, 0, 1, options.translationKey1Y, 0, 1, 2, 4};
  const std::vector<float> rotationTimes = {1, 3};
  const float h = 0.70710678f;
  const std::vector<float> rotations = {0, 0, 0, 1, 0, h, 0, h};  // x, y, z, w
  struct View {
    size_t offset, bytes;
  };
  std::vector<View> views;
  auto view = [&](const auto& values) { views.push_back({put(values), sizeof(values[0]) * values.size()}); };
  view(corners);
  view(cube);
  view(floor);
  view(quad);
  view(translationTimes);
  view(translations);
  view(rotationTimes);
  view(rotations);
  std::string viewText, accessorText;
  for (size_t i = 0; i < views.size(); ++i)
    viewText += (i ? "," : "") + std::string("{\"buffer\":0,\"byteOffset\":") + std::to_string(views[i].offset) +
                ",\"byteLength\":" + std::to_string(views[i].bytes) + "}";
  const std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,2]}],
"nodes":[{"name":"spinner","children":[1]},{"name":"box","mesh":0,"translation":[5,5,5]},{"name":"floor","mesh":1}],
"meshes":[{"name":"box","primitives":[{"attributes":{"POSITION":0},"indices":1}]},
          {"name":"floor","primitives":[{"attributes":{"POSITION":2},"indices":3}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[-0.5,-0.5,-0.5],"max":[0.5,0.5,0.5]},
  {"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"},
  {"bufferView":2,"componentType":5126,"count":4,"type":"VEC3","min":[-4,-1,-4],"max":[4,-1,4]},
  {"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"},
  {"bufferView":4,"componentType":5126,"count":3,"type":"SCALAR","min":[0],"max":[2]},
  {"bufferView":5,"componentType":5126,"count":3,"type":"VEC3"},
  {"bufferView":6,"componentType":5126,"count":2,"type":"SCALAR","min":[1],"max":[3]},
  {"bufferView":7,"componentType":5126,"count":2,"type":"VEC4"}],
"animations":[{"name":"move","samplers":[{"input":4,"output":5,"interpolation":"LINEAR"},{"input":6,"output":7,"interpolation":"LINEAR"}],
  "channels":[{"sampler":0,"target":{"node":)" +
                           std::to_string(options.translationNode) +
                           R"(,"path":"translation"}},{"sampler":1,"target":{"node":0,"path":"rotation"}}]}],
"bufferViews":[)" + viewText + R"(],
"buffers":[{"byteLength":)" + std::to_string(buffer.size()) +
                           R"(,"uri":"data:application/octet-stream;base64,)" + base64(buffer) + R"("}]})";
  std::ofstream(path) << json;
  return path;
}

}  // namespace sombra::test

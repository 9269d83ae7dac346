#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "mapped_file.hpp"
#include "readers.hpp"
#include "sombra/util/error.hpp"
#include "soup_assembler.hpp"
#include "text_scanner.hpp"

namespace sombra {
namespace {

const glm::vec3 kDefaultColor(0.6f);  // Assimp's OBJ default material

// Kd of every `newmtl` in an MTL file. A file that cannot be opened gives no materials, as in
// Assimp (the faces keep the default colour); a malformed Kd is an error naming the MTL file.
std::unordered_map<std::string, glm::vec3> readMaterials(const std::string& path) {
  std::unordered_map<std::string, glm::vec3> colors;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return colors;
  const MappedFile file(path);
  TextScanner text(file.bytes());
  glm::vec3* current = nullptr;
  while (!text.atEnd()) {
    const std::string_view keyword = text.tokenOnLine();
    if (keyword == "newmtl") {
      current = &(colors[std::string(text.restOfLine())] = kDefaultColor);
    } else if (keyword == "Kd" && current != nullptr) {
      float c[3];
      int n = 0;
      for (std::string_view t = text.tokenOnLine(); !t.empty() && n < 3; t = text.tokenOnLine(), ++n) {
        if (parseFloat(t, c[n]) != NumberStatus::Ok)
          throw InputError(path, fmt::format("line {}: Kd '{}' is not a number", text.line(), t));
      }
      if (n == 0) throw InputError(path, fmt::format("line {}: Kd without a colour", text.line()));
      *current = n == 3 ? glm::vec3(c[0], c[1], c[2]) : glm::vec3(c[0]);
    }
    text.nextLine();
  }
  return colors;
}

class ObjParser {
 public:
  ObjParser(const std::string& path, std::string_view bytes, Scene& scene)
      : path_(path), text_(bytes), scene_(scene), out_(path, scene) {
    // A vertex line is at least "v 0 0 0\n" and a face line "f 1 2 3\n": never reserve more than the file could hold.
    scene_.positions.reserve(bytes.size() / 64);
    scene_.triangles.reserve(bytes.size() / 48);
  }

  void parse() {
    while (!text_.atEnd()) {
      const std::string_view keyword = text_.tokenOnLine();
      if (keyword == "v") {
        vertex();
      } else if (keyword == "f") {
        face();
      } else if (keyword == "o") {
        const std::string name(text_.tokenOnLine());
        if (!meshOpen_ || name != group_) startMesh(name);
        group_ = name;
      } else if (keyword == "g") {
        const std::string name(text_.restOfLine());
        if (!meshOpen_ || name != group_) startMesh(name);
        group_ = name;
      } else if (keyword == "usemtl") {
        useMaterial(std::string(text_.restOfLine()));
      } else if (keyword == "mtllib") {
        const std::string file(text_.restOfLine());
        const auto colors = readMaterials((std::filesystem::path(path_).parent_path() / file).string());
        materials_.insert(colors.begin(), colors.end());
      }
      text_.nextLine();
    }
    out_.finish();
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_, fmt::format("line {}: {}", text_.line(), problem));
  }

  glm::vec3 colorOf(const std::string& material) const {
    const auto it = materials_.find(material);
    return it == materials_.end() ? kDefaultColor : it->second;
  }

  // Meshes without a name take "mesh <i>", i their number among the meshes kept, like
  // importScene's Assimp meshes.
  void startMesh(const std::string& name) {
    const size_t index = scene_.meshes.size() - (meshOpen_ && out_.currentMesh().triangleCount == 0 ? 1 : 0);
    out_.beginMesh(name.empty() ? fmt::format("mesh {}", index) : name, colorOf(material_));
    meshOpen_ = true;
  }

  void useMaterial(std::string name) {
    if (meshOpen_ && out_.currentMesh().triangleCount > 0 && name != material_) {
      material_ = std::move(name);
      startMesh(material_);
      return;
    }
    material_ = std::move(name);
    if (meshOpen_) out_.currentMesh().baseColor = colorOf(material_);
  }

  void checkCoordinate(NumberStatus status, float value, std::string_view token) const {
    const size_t v = scene_.positions.size();
    if (status == NumberStatus::Malformed) fail(fmt::format("vertex {} coordinate '{}' is not a number", v, token));
    if (status == NumberStatus::OutOfRange || !std::isfinite(value))
      fail(fmt::format("vertex {} is not finite: '{}'", v, token));
  }

  void vertex() {
    float c[3];
    for (float& value : c) {
      const std::string_view t = text_.tokenOnLine();
      if (t.empty()) fail(fmt::format("vertex {} has fewer than 3 coordinates", scene_.positions.size()));
      const NumberStatus status = parseFloat(t, value);
      checkCoordinate(status, value, t);
    }
    if (scene_.positions.size() == std::numeric_limits<uint32_t>::max()) fail("more than 2^32 - 1 vertices");
    scene_.positions.emplace_back(c[0], c[1], c[2]);
  }

  void face() {
    corners_.clear();
    const int64_t count = static_cast<int64_t>(scene_.positions.size());
    for (std::string_view t = text_.tokenOnLine(); !t.empty(); t = text_.tokenOnLine()) {
      const std::string_view number = t.substr(0, t.find('/'));
      int64_t index = 0;
      if (parseInteger(number, index) != NumberStatus::Ok) fail(fmt::format("face corner '{}' is not an index", t));
      if (index == 0) fail(fmt::format("face corner '{}': vertex index 0 (OBJ counts from 1)", t));
      const int64_t absolute = index > 0 ? index - 1 : count + index;
      if (absolute < 0 || absolute >= count)
        fail(fmt::format("face vertex index {} out of range ({} vertices defined so far)", index, count));
      corners_.push_back(static_cast<uint32_t>(absolute));
    }
    if (corners_.size() < 3) return;
    if (!meshOpen_) {
      startMesh("defaultobject");
      group_ = "defaultobject";
    }
    out_.polygon(corners_);
  }

  const std::string& path_;
  TextScanner text_;
  Scene& scene_;
  SoupAssembler out_;
  std::unordered_map<std::string, glm::vec3> materials_;
  std::string group_;     // name of the current `o` or `g`
  std::string material_;  // of the last `usemtl`
  bool meshOpen_ = false;
  std::vector<uint32_t> corners_;  // of the face being read, reused
};

}  // namespace

Scene readObj(const std::string& path, std::string_view bytes) {
  Scene scene;
  ObjParser(path, bytes, scene).parse();
  return scene;
}

}  // namespace sombra

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "readers.hpp"
#include "sombra/util/error.hpp"
#include "soup_assembler.hpp"
#include "text_scanner.hpp"

namespace sombra {
namespace {

constexpr size_t kHeaderSize = 80, kFacetSize = 50;

uint32_t littleEndian32(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return std::endian::native == std::endian::little ? v : __builtin_bswap32(v);
}

// Materialise's "COLOR=" followed by r, g, b, a bytes anywhere in the 80-byte header, as Assimp reads it.
glm::vec3 headerColor(std::string_view header) {
  const size_t at = header.find("COLOR=");
  if (at == std::string_view::npos || at + 6 + 3 > header.size()) return glm::vec3(1.0f);
  const auto channel = [&](size_t i) { return static_cast<unsigned char>(header[at + 6 + i]) / 255.0f; };
  return {channel(0), channel(1), channel(2)};
}

bool isBinary(std::string_view bytes) {
  if (bytes.size() < kHeaderSize + 4) return false;
  const uint64_t count = littleEndian32(bytes.data() + kHeaderSize);
  return kHeaderSize + 4 + count * kFacetSize == bytes.size();
}

Scene readBinary(const std::string& path, std::string_view bytes) {
  Scene scene;
  SoupAssembler out(path, scene);
  const uint32_t count = littleEndian32(bytes.data() + kHeaderSize);
  scene.positions.reserve(uint64_t{count} * 3);
  scene.triangles.reserve(count);
  out.beginMesh("mesh 0", headerColor(bytes.substr(0, kHeaderSize)));
  for (uint64_t f = 0; f < count; ++f) {
    const size_t facet = kHeaderSize + 4 + f * kFacetSize;
    for (int v = 0; v < 3; ++v) {
      float c[3];
      for (int k = 0; k < 3; ++k) {
        const size_t at = facet + 12 + 12 * v + 4 * k;
        c[k] = std::bit_cast<float>(littleEndian32(bytes.data() + at));
        if (!std::isfinite(c[k]))
          throw InputError(path, fmt::format("byte {}: facet {} vertex {} is not finite ({})", at, f, v, c[k]));
      }
      scene.positions.emplace_back(c[0], c[1], c[2]);
    }
    const uint32_t first = static_cast<uint32_t>(3 * f);
    out.triangle(first, first + 1, first + 2);
  }
  out.finish();
  return scene;
}

class AsciiParser {
 public:
  AsciiParser(const std::string& path, std::string_view bytes, Scene& scene)
      : path_(path), text_(bytes), scene_(scene), out_(path, scene) {
    // A facet takes more than 100 bytes of text.
    scene_.positions.reserve(bytes.size() / 40);
    scene_.triangles.reserve(bytes.size() / 120);
  }

  void parse() {
    for (std::string_view t = text_.token(); !t.empty(); t = text_.token()) {
      if (t != "solid") fail(fmt::format("expected 'solid', got '{}'", clip(t)));
      const std::string_view name = text_.tokenOnLine();
      out_.beginMesh(name.empty() ? fmt::format("mesh {}", solids_) : std::string(name), glm::vec3(1.0f));
      ++solids_;
      text_.nextLine();
      solid();
    }
    out_.finish();
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_, fmt::format("line {}: {}", text_.line(), problem));
  }
  // A token of binary garbage can be long; messages show its start.
  static std::string_view clip(std::string_view t) { return t.substr(0, 40); }

  // The facets up to `endsolid` (or the end of the file).
  void solid() {
    for (std::string_view t = text_.token(); !t.empty(); t = text_.token()) {
      if (t == "endsolid") {
        text_.nextLine();
        return;
      }
      if (t != "facet") fail(fmt::format("expected 'facet' or 'endsolid', got '{}'", clip(t)));
      expect("normal");
      for (int k = 0; k < 3; ++k) text_.token();  // the normal is not used
      facet();
    }
  }

  void facet() {
    expect("outer");
    expect("loop");
    corners_.clear();
    std::string_view t = text_.token();
    for (; t == "vertex"; t = text_.token()) {
      float c[3];
      for (float& value : c) {
        const std::string_view number = text_.tokenOnLine();
        const NumberStatus status = parseFloat(number, value);
        if (status == NumberStatus::Malformed)
          fail(fmt::format("vertex coordinate '{}' is not a number", clip(number)));
        if (status == NumberStatus::OutOfRange || !std::isfinite(value))
          fail(fmt::format("vertex {} is not finite: '{}'", scene_.positions.size(), number));
      }
      corners_.push_back(static_cast<uint32_t>(scene_.positions.size()));
      scene_.positions.emplace_back(c[0], c[1], c[2]);
    }
    if (t.empty()) fail("the file ends where 'endloop' was expected");
    if (t != "endloop") fail(fmt::format("expected 'vertex' or 'endloop', got '{}'", clip(t)));
    if (corners_.size() < 3) fail(fmt::format("facet with {} vertices", corners_.size()));
    expect("endfacet");
    out_.polygon(corners_);
  }

  void expect(std::string_view word) {
    const std::string_view t = text_.token();
    if (t != word)
      fail(t.empty() ? fmt::format("the file ends where '{}' was expected", word)
                     : fmt::format("expected '{}', got '{}'", word, clip(t)));
  }

  const std::string& path_;
  TextScanner text_;
  Scene& scene_;
  SoupAssembler out_;
  uint64_t solids_ = 0;
  std::vector<uint32_t> corners_;  // of the facet being read, reused
};

}  // namespace

Scene readStl(const std::string& path, std::string_view bytes) {
  if (isBinary(bytes)) return readBinary(path, bytes);
  size_t start = 0;
  while (start < bytes.size() && (isBlank(bytes[start]) || bytes[start] == '\n')) ++start;
  if (bytes.substr(start, 5) != "solid")
    throw InputError(path, fmt::format("neither binary STL (size {} is not 84 + 50 x the header's triangle count) "
                                       "nor ASCII STL (does not start with 'solid')",
                                       bytes.size()));
  Scene scene;
  AsciiParser(path, bytes, scene).parse();
  return scene;
}

}  // namespace sombra
